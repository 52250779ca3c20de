# pcl_terrain pipeline parameters for an FX6 mounted like data set II (§5.4): about 0.5 m above
# the ground, pitched about 25° down — the mounting of the simulated drives (samples/worlds).
# The reference plane starts at this mounting instead of an unrestricted first fit.
ground:
  mounting:
    height: 0.5
    pitch_deg: 25
