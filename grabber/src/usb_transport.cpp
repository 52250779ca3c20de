// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/usb_transport.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

#ifdef PCL_TERRAIN_HAVE_LIBUSB
#include <libusb.h>
#endif

namespace pcl_terrain::fx6 {

std::string
usbIdString(std::uint16_t vendor_id, std::uint16_t product_id)
{
  char text[16];
  std::snprintf(text, sizeof(text), "%04x:%04x", unsigned{vendor_id}, unsigned{product_id});
  return text;
}

std::string
usbUdevRule(std::uint16_t vendor_id, std::uint16_t product_id)
{
  char rule[160];
  std::snprintf(rule, sizeof(rule),
                "SUBSYSTEM==\"usb\", ATTRS{idVendor}==\"%04x\", ATTRS{idProduct}==\"%04x\", "
                "MODE=\"0660\", GROUP=\"plugdev\"",
                unsigned{vendor_id}, unsigned{product_id});
  return rule;
}

UsbTransport::UsbTransport(const Parameters& parameters) : parameters_(parameters)
{
  const char* where = "pcl_terrain::fx6::UsbTransport";
  if (parameters.vendor_id == 0 && parameters.product_id == 0)
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[" << where << "] vendor_id:product_id = 0000:0000; expected the FX6's "
                             "ids (they are not public: `lsusb` shows them), e.g. usb:VID:PID");
  if (!(parameters.endpoint_in & 0x80))
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] endpoint_in = 0x" << std::hex
                                            << unsigned{parameters.endpoint_in}
                                            << "; expected an IN endpoint (bit 7 set)");
  if (parameters.endpoint_out & 0x80)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] endpoint_out = 0x" << std::hex
                                            << unsigned{parameters.endpoint_out}
                                            << "; expected an OUT endpoint (bit 7 clear)");
}

std::string
UsbTransport::describe() const
{
  return "usb:" + usbIdString(parameters_.vendor_id, parameters_.product_id);
}

#ifdef PCL_TERRAIN_HAVE_LIBUSB

struct UsbTransport::Device {
  libusb_context* context{nullptr};
  libusb_device_handle* handle{nullptr};
  bool claimed{false};
  int interface_number{0};

  ~Device()
  {
    if (claimed)
      libusb_release_interface(handle, interface_number);
    if (handle)
      libusb_close(handle);
    if (context)
      libusb_exit(context);
  }
};

UsbTransport::~UsbTransport() { close(); }

bool
UsbTransport::isOpen() const noexcept
{
  return device_ && device_->claimed;
}

void
UsbTransport::open()
{
  if (isOpen())
    return;
  auto device = std::make_unique<Device>();
  device->interface_number = parameters_.interface_number;
  int status = libusb_init(&device->context);
  if (status != 0) {
    device->context = nullptr;
    PCL_TERRAIN_THROW(DeviceError, describe() << ": cannot initialise libusb-1.0 ("
                                              << libusb_error_name(status)
                                              << "); is /dev/bus/usb available?");
  }
  libusb_device** list = nullptr;
  const ssize_t count = libusb_get_device_list(device->context, &list);
  if (count < 0)
    PCL_TERRAIN_THROW(DeviceError, describe() << ": cannot list USB devices ("
                                              << libusb_error_name(static_cast<int>(count))
                                              << ")");
  libusb_device* found = nullptr;
  for (ssize_t i = 0; i < count && !found; ++i) {
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(list[i], &descriptor) == 0 &&
        descriptor.idVendor == parameters_.vendor_id &&
        descriptor.idProduct == parameters_.product_id)
      found = list[i];
  }
  if (!found) {
    libusb_free_device_list(list, 1);
    PCL_TERRAIN_THROW(DeviceError, describe() << ": no such USB device (is the FX6 plugged in? "
                                                 "`lsusb` lists the connected devices and "
                                                 "their ids)");
  }
  const int bus = libusb_get_bus_number(found);
  const int address = libusb_get_device_address(found);
  status = libusb_open(found, &device->handle);
  libusb_free_device_list(list, 1);
  if (status == LIBUSB_ERROR_ACCESS)
    PCL_TERRAIN_THROW(DeviceError,
                      describe() << " (bus " << bus << ", device " << address
                                 << "): permission denied; install the udev rule\n  "
                                 << usbUdevRule(parameters_.vendor_id, parameters_.product_id)
                                 << "\nas /etc/udev/rules.d/60-fx6.rules, run `sudo udevadm "
                                    "control --reload && sudo udevadm trigger`, replug the "
                                    "sensor and make sure you are in the plugdev group");
  if (status != 0) {
    device->handle = nullptr;
    PCL_TERRAIN_THROW(DeviceError, describe() << ": cannot open (" << libusb_error_name(status)
                                              << ")");
  }
  // Detach a kernel driver (cdc_acm, ftdi_sio, …) while we hold the interface; libusb
  // re-attaches it when the interface is released.
  libusb_set_auto_detach_kernel_driver(device->handle, 1);
  status = libusb_claim_interface(device->handle, parameters_.interface_number);
  if (status != 0)
    PCL_TERRAIN_THROW(DeviceError, describe() << ": cannot claim interface "
                                              << parameters_.interface_number << " ("
                                              << libusb_error_name(status)
                                              << (status == LIBUSB_ERROR_BUSY
                                                      ? "; another program is using the sensor"
                                                      : "")
                                              << ")");
  device->claimed = true;
  device_ = std::move(device);
}

void
UsbTransport::close() noexcept
{
  device_.reset();
}

void
UsbTransport::write(const std::uint8_t* data, std::size_t size)
{
  if (!isOpen())
    PCL_TERRAIN_THROW(DeviceError, describe() << ": write on a closed device");
  int transferred = 0;
  const int status = libusb_bulk_transfer(device_->handle, parameters_.endpoint_out,
                                          const_cast<std::uint8_t*>(data), static_cast<int>(size),
                                          &transferred, 1000);
  if (status != 0 || static_cast<std::size_t>(transferred) != size)
    PCL_TERRAIN_THROW(DeviceError, describe() << ": device lost while writing ("
                                              << libusb_error_name(status) << ", " << transferred
                                              << " of " << size << " bytes)");
}

Transport::ReadResult
UsbTransport::read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout)
{
  if (!isOpen())
    PCL_TERRAIN_THROW(DeviceError, describe() << ": read on a closed device");
  ReadResult result;
  int transferred = 0;
  const int length =
      static_cast<int>(std::min<std::size_t>(capacity, std::numeric_limits<int>::max()));
  const unsigned timeout_ms = timeout.count() > 0 ? static_cast<unsigned>(timeout.count()) : 1;
  const int status = libusb_bulk_transfer(device_->handle, parameters_.endpoint_in, buffer,
                                          length, &transferred, timeout_ms);
  if (status != 0 && status != LIBUSB_ERROR_TIMEOUT)
    PCL_TERRAIN_THROW(DeviceError, describe() << ": device lost ("
                                              << libusb_error_name(status) << ")");
  result.size = static_cast<std::size_t>(transferred);
  result.host_stamp_us = hostNowUs();
  return result;
}

#else // built without libusb-1.0

struct UsbTransport::Device {};

UsbTransport::~UsbTransport() = default;

bool
UsbTransport::isOpen() const noexcept
{
  return false;
}

void
UsbTransport::open()
{
  PCL_TERRAIN_THROW(DeviceError, describe() << ": pcl_terrain was built without libusb-1.0 "
                                               "(PCL_TERRAIN_WITH_LIBUSB=OFF); use a serial: "
                                               "source or rebuild with libusb-1.0-0-dev");
}

void
UsbTransport::close() noexcept
{}

void
UsbTransport::write(const std::uint8_t*, std::size_t)
{
  PCL_TERRAIN_THROW(DeviceError, describe() << ": write on a closed device");
}

Transport::ReadResult
UsbTransport::read(std::uint8_t*, std::size_t, std::chrono::milliseconds)
{
  PCL_TERRAIN_THROW(DeviceError, describe() << ": read on a closed device");
}

#endif

} // namespace pcl_terrain::fx6
