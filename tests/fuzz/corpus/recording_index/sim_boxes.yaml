format: pcl_terrain FX6 recording 1
source: sim:boxes
rate_hz: 16
tx_ticks: 3000
ty_ticks: 600000
half_angle_x_deg: 12.5
half_angle_y_deg: 15
alpha_deg: -21
gamma_deg: 48
lidar_R_driver: [0, 0, 1, 0, 1, 0, -1, 0, 0]
frames: 32
dropped: 0
corrupt: 1
measured_rate_hz: 15.98
duration_s: 2.0025
