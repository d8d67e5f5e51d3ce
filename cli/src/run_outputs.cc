#include "swarmsim/cli/run_outputs.h"

#include <stdio_ext.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include "swarmsim/interface/channels.h"
#include "swarmsim/metrics_t.hpp"
#include "swarmsim/sim_event_batch_t.hpp"
#include "swarmsim/swarm_state_t.hpp"

namespace swarmsim::cli {

namespace {

constexpr const char* kTrajectoryHeader =
    "t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,"
    "est_x_m,est_y_m,est_z_m,est_vx_mps,est_vy_mps,est_vz_mps,mode,battery_soc,energy_wh\n";

// lcm.log names channels without the run id, so that two runs of one scenario and seed
// give identical logs.
constexpr const char* kLogChannelPrefix = "SWARMSIM/";

}  // namespace

RunOutputs::RunOutputs(const OutputFiles& files, const OutputsParams& outputs, TimeNs step_ns)
    : events_(files.events),
      trajectories_(files.trajectories),
      log_path_(files.lcm_log),
      step_ns_(step_ns),
      sample_period_ns_(
          outputs.trajectory_rate_hz > 0 ? SecondsToNs(1.0 / outputs.trajectory_rate_hz) : 0),
      excluded_kinds_(EventKinds(outputs.exclude_events)) {
  trajectories_.Append(kTrajectoryHeader);
  if (!files.lcm_log.empty()) {
    log_ = std::make_unique<lcm::LogFile>(files.lcm_log, "w");
    if (!log_->good()) throw OutputError(files.lcm_log, errno);
  }
}

RunOutputs::~RunOutputs() = default;

void RunOutputs::TakeEvents(const cosim::Message& message) {
  sim_event_batch_t batch = message.Decode<sim_event_batch_t>();
  std::int32_t index = 0;
  for (const sim_event_t& e : batch.events) {
    if (excluded_kinds_.contains(e.kind)) {
      ++index;
      continue;
    }
    nlohmann::ordered_json line;
    line["t_s"] = NsToSeconds(e.t_ns);
    line["t_ns"] = e.t_ns;
    line["source"] = batch.source;
    line["uav"] = e.uav;
    line["kind"] = e.kind;
    nlohmann::ordered_json detail = nlohmann::ordered_json::parse(e.detail, nullptr, false);
    if (detail.is_object()) {
      for (auto& [key, value] : detail.items()) line[key] = value;
    }
    pending_.push_back({e.t_ns, message.header.step, message.header.sender, message.header.seq,
                        index++, line.dump()});
  }
}

void RunOutputs::TakeState(const cosim::Message& message) {
  if (sample_period_ns_ == 0) return;
  swarm_state_t state = message.Decode<swarm_state_t>();
  if (state.header.t_ns < next_sample_ns_) return;
  next_sample_ns_ = (state.header.t_ns / sample_period_ns_ + 1) * sample_period_ns_;
  char row[512];
  for (const uav_state_t& u : state.uavs) {
    const auto& p = u.truth.position_m;
    const auto& v = u.truth.velocity_mps;
    const auto& q = u.truth.attitude_wxyz;
    const auto& ep = u.estimate.position_m;
    const auto& ev = u.estimate.velocity_mps;
    std::snprintf(row, sizeof row,
                  "%.3f,%d,"                        // t_s, uav
                  "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,"  // truth position, velocity
                  "%.6f,%.6f,%.6f,%.6f,"            // truth attitude
                  "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,"  // estimated position, velocity
                  "%d,%.6f,%.6f\n",                 // mode, battery, energy
                  NsToSeconds(state.header.t_ns), u.id, p[0], p[1], p[2], v[0], v[1], v[2], q[0],
                  q[1], q[2], q[3], ep[0], ep[1], ep[2], ev[0], ev[1], ev[2], u.mode, u.battery_soc,
                  u.energy_used_wh);
    trajectories_.Append(row);
  }
}

void RunOutputs::FlushEventsBefore(std::int64_t t_ns) {
  auto order = [](const PendingEvent& a, const PendingEvent& b) {
    return std::tie(a.t_ns, a.sender, a.step, a.seq, a.index) <
           std::tie(b.t_ns, b.sender, b.step, b.seq, b.index);
  };
  std::sort(pending_.begin(), pending_.end(), order);
  auto end = std::find_if(pending_.begin(), pending_.end(),
                          [&](const PendingEvent& e) { return e.t_ns >= t_ns; });
  for (auto it = pending_.begin(); it != end; ++it) {
    it->line += '\n';
    events_.Append(it->line);
  }
  events_written_ += end - pending_.begin();
  pending_.erase(pending_.begin(), end);
}

void RunOutputs::OnStep(const cosim::Window& window, const cosim::Inputs& inputs) {
  for (const auto& [channel, messages] : inputs.All()) {
    for (const cosim::Message& m : messages) {
      if (channel == channels::kEvents) TakeEvents(m);
      if (channel == channels::kSwarmState) TakeState(m);
      if (channel == channels::kMetrics) {
        metrics_t metrics = m.Decode<metrics_t>();
        metrics_[metrics.name] = metrics.json;
      }
      if (log_) {
        lcm::LogEvent event;
        event.eventnum = log_event_number_++;
        event.timestamp = m.header.t_ns / 1000;
        event.channel = std::string(kLogChannelPrefix) + channel;
        event.datalen = static_cast<int32_t>(m.bytes.size());
        event.data = const_cast<std::uint8_t*>(m.bytes.data());
        if (log_->writeEvent(&event) != 0) FailLog(errno);
      }
    }
  }
  // Participants may stamp events up to one window in the past (netsim runs a window behind).
  FlushEventsBefore(window.t_begin_ns - step_ns_);
  if (window.step % 100 == 0) Flush();
}

void RunOutputs::Flush() {
  events_.Flush();
  trajectories_.Flush();
  if (log_) {
    if (std::fflush(log_->getFilePtr()) != 0) FailLog(errno);
    log_whole_bytes_ = ::ftello(log_->getFilePtr());
  }
}

void RunOutputs::FailLog(int error) {
  // Drop what stdio still holds and cut the file back to its last whole event.
  std::FILE* file = log_->getFilePtr();
  ::__fpurge(file);
  if (::ftruncate(::fileno(file), log_whole_bytes_) == 0)
    ::fseeko(file, log_whole_bytes_, SEEK_SET);
  throw OutputError(log_path_, error);
}

void RunOutputs::Finish() {
  FlushEventsBefore(kNeverNs);
  Flush();
  events_.Close();
  trajectories_.Close();
  log_.reset();  // flushed above: closing has nothing left to write
}

}  // namespace swarmsim::cli
