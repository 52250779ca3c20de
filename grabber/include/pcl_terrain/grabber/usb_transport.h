// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/transport.h>

#include <cstdint>
#include <memory>
#include <string>

namespace pcl_terrain::fx6 {

/** \brief The FX6 through libusb-1.0 bulk endpoints, without a kernel serial driver.
 * \details Opens the first device with the given vendor and product id, detaches a kernel driver
 * bound to the interface, claims it and moves the byte stream over one bulk IN and one bulk OUT
 * endpoint. This suits a sensor whose USB interface is a plain bulk byte pipe (a CDC ACM data
 * interface, for instance); behind a USB–serial bridge that frames its packets (FTDI adds two
 * status bytes per packet) use SerialTransport instead. The FX6's ids are not public, so they
 * must be given (`lsusb` shows them).
 * \note Built only with PCL_TERRAIN_WITH_LIBUSB; otherwise open() throws DeviceError saying so.
 * libusb.h is not exposed.
 * \ingroup grabber
 */
class UsbTransport : public Transport {
public:
  /** \brief Settings. */
  struct Parameters {
    /** \brief USB vendor id; 0 together with product_id 0 means "not configured". */
    std::uint16_t vendor_id{0};
    /** \brief USB product id. */
    std::uint16_t product_id{0};
    /** \brief Interface number to claim. */
    int interface_number{0};
    /** \brief Bulk IN endpoint address (bit 7 set). */
    std::uint8_t endpoint_in{0x81};
    /** \brief Bulk OUT endpoint address (bit 7 clear). */
    std::uint8_t endpoint_out{0x02};
  };

  /** \brief Stores the settings; opens nothing.
   * \throws InvalidParameter if the ids are not configured or an endpoint has the wrong direction
   */
  explicit UsbTransport(const Parameters& parameters);
  ~UsbTransport() override;

  UsbTransport(const UsbTransport&) = delete;
  UsbTransport&
  operator=(const UsbTransport&) = delete;

  /** \brief Finds, opens and claims the device.
   * \throws DeviceError naming the ids: libusb unavailable, no such device, permission denied
   * (with the udev rule to install), interface busy
   */
  void
  open() override;
  void
  close() noexcept override;
  bool
  isOpen() const noexcept override;
  bool
  isLive() const noexcept override
  {
    return true;
  }
  void
  write(const std::uint8_t* data, std::size_t size) override;
  ReadResult
  read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) override;
  std::string
  describe() const override;

private:
  struct Device;
  Parameters parameters_;
  std::unique_ptr<Device> device_;
};

/** \brief The udev rule that gives the `plugdev` group access to the device with these ids.
 * \details Install it as /etc/udev/rules.d/60-fx6.rules, run
 * `sudo udevadm control --reload && sudo udevadm trigger` and replug the sensor.
 */
std::string
usbUdevRule(std::uint16_t vendor_id, std::uint16_t product_id);

/** \brief "VVVV:PPPP" in lower-case hex. */
std::string
usbIdString(std::uint16_t vendor_id, std::uint16_t product_id);

} // namespace pcl_terrain::fx6
