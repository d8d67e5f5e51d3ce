// The mission a MUSCOP module entry flies: its waypoints or its QGroundControl file.
#pragma once

#include <stdexcept>
#include <string>

#include "swarmsim/core/geodesy.h"
#include "swarmsim/muscop/mission.h"
#include "swarmsim/muscop/muscop_params.h"

namespace swarmsim::muscop {

/// Why a module entry's mission cannot be made: the parameter at fault (`mission_file` or
/// `waypoints`) and the problem; what() is "muscop: KEY: PROBLEM".
class MissionError : public std::runtime_error {
 public:
  MissionError(std::string key, std::string problem);
  const std::string& key() const { return key_; }          ///< mission_file or waypoints
  const std::string& problem() const { return problem_; }  ///< e.g. "FILE:3: unsupported ..."

 private:
  std::string key_;
  std::string problem_;
};

/// The mission of `params`: its `waypoints` (in `waypoint_frame`, WGS84 through `frame`)
/// or its `mission_file`. Throws MissionError when both or neither are given, when the
/// file cannot be read, or with "FILE:N: problem" for line N of a malformed file.
Mission MakeMission(const MuscopParams& params, const geodesy::LocalFrame& frame);

}  // namespace swarmsim::muscop
