// Helpers for the tests that run inside the VM against the vivid driver.
#pragma once

#include <string>

namespace uno::test {

// The first V4L2 capture node whose driver is vivid, or "" when none is.
std::string find_vivid_capture();

// Presses vivid's "Disconnect" button control (vivid's test controls
// class): the driver then behaves as a USB camera that was unplugged.
// Returns an error text, or "" on success.
std::string press_vivid_disconnect(const std::string& device);

}  // namespace uno::test
