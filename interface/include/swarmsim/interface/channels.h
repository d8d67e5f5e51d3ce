// Channel names of the swarmsim bus. Every channel carries the run id, so that
// runs sharing a host (and even an LCM port) never hear each other:
//   SWARMSIM/<run_id>/<short name>
#pragma once

#include <string>
#include <string_view>

namespace swarmsim::channels {

// Co-simulation control (cosim_*_t types).
inline constexpr std::string_view kHello = "HELLO";    ///< cosim_hello_t, participant -> coordinator
inline constexpr std::string_view kStep = "STEP";      ///< cosim_step_t, coordinator -> all
inline constexpr std::string_view kReady = "READY";    ///< cosim_ready_t, participant -> coordinator
inline constexpr std::string_view kResend = "RESEND";  ///< cosim_resend_t, receiver -> publisher

// Data (every type starts with a cosim_header_t).
inline constexpr std::string_view kSwarmState = "SWARM_STATE";  ///< swarm_state_t, engine
inline constexpr std::string_view kCommands = "COMMANDS";       ///< uav_command_batch_t, modules
inline constexpr std::string_view kRadioTx = "RADIO_TX";        ///< radio_tx_batch_t, modules
inline constexpr std::string_view kRadioRx = "RADIO_RX";        ///< radio_rx_batch_t, netsim
inline constexpr std::string_view kEvents = "EVENTS";           ///< sim_event_batch_t, everyone
inline constexpr std::string_view kFaults = "FAULTS";           ///< fault_t, modules
inline constexpr std::string_view kPhase = "PHASE";             ///< phase_t, modules
inline constexpr std::string_view kCamera = "CAMERA";           ///< camera_frame_t, engine
inline constexpr std::string_view kCameraControl = "CAMERA_CONTROL";  ///< camera_control_t, modules
inline constexpr std::string_view kSwarmCommand = "SWARM_COMMAND";  ///< swarm_command_t, python
inline constexpr std::string_view kMetrics = "METRICS";         ///< metrics_t, everyone, FINISH step

/// Prefix of every channel of run `run_id`: "SWARMSIM/<run_id>/".
inline std::string Prefix(std::string_view run_id) {
  return "SWARMSIM/" + std::string(run_id) + "/";
}

/// Full channel name of `short_name` in run `run_id`.
inline std::string Name(std::string_view run_id, std::string_view short_name) {
  return Prefix(run_id) + std::string(short_name);
}

}  // namespace swarmsim::channels
