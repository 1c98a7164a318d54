#pragma once
/// @file
/// A wheelset's two wheel–rail pairs, as the scenario's `contact` keys place them (io/contact_io.hpp
/// reads them).

#include "hstdyn/contact/wheel_rail_pair.hpp"

namespace hstdyn {

struct ContactPairs {
  contact::WheelRailPair left, right;
};

}  // namespace hstdyn
