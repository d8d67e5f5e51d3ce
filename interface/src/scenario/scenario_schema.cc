// The scenario schema, section by section. docs/scenario.md describes the same keys.
#include <memory>

#include "swarmsim/scenario/scenario.h"

namespace swarmsim::scenario {

namespace {


std::shared_ptr<Schema> CosimSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("step_ms", 10.0, 0.1, 1000.0, "exchange step of the lockstep [ms]")
      .Double("timeout_s", 3.0, 0.1, 3600.0,
              "a participant silent this long during a step fails the run [s]")
      .Double("startup_timeout_s", 30.0, 1.0, 3600.0, "time every participant has to join [s]")
      .Bool("end_when_done", true, "end the run early once every algorithm module is done")
      .Enum("transport", "auto", {"auto", "shm", "lcm"},
            "bus between the processes: shared memory (this host), LCM over UDP multicast, or "
            "auto = shm unless a Python module takes part (Python participants speak LCM)")
      .Enum("cpu_affinity", "auto", {"auto", "none"},
            "auto = pin the coordinator and the participants to the CPUs the run may use, balanced "
            "by their measured work per step, once the steps hold real work (wall time only, never "
            "results); none = leave placement to the scheduler (for several runs at once)");
  return s;
}

std::shared_ptr<Schema> OriginSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("lat_deg", 39.4823, -90.0, 90.0, "WGS84 latitude of the local ENU origin [deg]")
      .Double("lon_deg", -0.3464, -180.0, 180.0, "WGS84 longitude of the origin [deg]")
      .Double("alt_m", 0.0, -500.0, 9000.0, "altitude of the origin above the ellipsoid [m]");
  return s;
}

std::shared_ptr<Schema> ClustersSchema() {
  auto s = std::make_shared<Schema>();
  s->Int("small_count", 5, 1, 100000,
         "UAVs in the small cluster (the last ids; the large one holds the rest, >= 1)")
      .Enum("shape", "matrix", {"linear", "circle", "matrix", "mesh", "random"},
            "layout inside each cluster, spacing_m apart")
      .Double("separation_m", 500.0, 1.0, 1e6, "distance between the two cluster centres [m]");
  return s;
}

std::shared_ptr<Schema> UavsSchema() {
  auto s = std::make_shared<Schema>();
  s->Int("count", 10, 1, 100000, "number of UAVs")
      .Enum("layout", "grid",
            {"grid", "line", "linear", "circle", "matrix", "mesh", "random", "two_clusters"},
            "ground layout before take-off: grid/line (rows from a corner), the formation "
            "shapes linear/circle/matrix/mesh/random (ArduSim's rules, "
            "docs/algorithms-planning.md) or two_clusters (thesis Fig. 4.11); computed by the "
            "engine")
      .Double("spacing_m", 10.0, 0.5, 1e5,
              "distance between neighbours on the ground (formation shapes: minimum distance) [m]")
      .Vec3("center_m", std::array<double, 3>{0, 0, 0}, "centre of the ground layout, ENU [m]")
      .Double("heading_deg", 0.0, -360.0, 360.0,
              "formation shapes: layout axis; two_clusters: direction from the large to the "
              "small cluster; counter-clockwise from east [deg]")
      .Map("clusters", ClustersSchema(), "layout two_clusters: the second, smaller cluster");
  return s;
}

std::shared_ptr<Schema> SensorsSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("gnss_sigma_horizontal_m", 1.5, 0.0, 100.0, "GNSS error std per horizontal axis [m]")
      .Double("gnss_sigma_vertical_m", 3.0, 0.0, 100.0, "GNSS altitude error std [m]")
      .Double("gnss_time_constant_s", 30.0, 0.01, 1e5, "correlation time of the GNSS error [s]")
      .Double("baro_sigma_m", 0.5, 0.0, 100.0, "barometric altitude error std [m]")
      .Double("velocity_sigma_mps", 0.05, 0.0, 10.0, "velocity estimate error std per axis [m/s]");
  return s;
}

std::shared_ptr<Schema> WindSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("speed_mps", 0.0, 0.0, 40.0, "mean wind speed [m/s]")
      .Double("from_deg", 0.0, 0.0, 360.0, "direction the wind blows from, clockwise from north [deg]")
      .Double("turbulence_sigma_horizontal_mps", -1.0, -1.0, 20.0,
              "turbulence std per horizontal axis [m/s]; -1 = MIL-F-8785C low altitude (0.19 x mean)")
      .Double("turbulence_sigma_vertical_mps", -1.0, -1.0, 20.0,
              "vertical turbulence std [m/s]; -1 = 0.1 x mean");
  return s;
}

std::shared_ptr<Schema> BatterySchema() {
  auto s = std::make_shared<Schema>();
  s->Double("capacity_ah", 5.1, 0.01, 1000.0, "pack capacity [Ah] (Iris 3S 5100 mAh)")
      .Int("series_cells", 3, 1, 24, "cells in series")
      .Double("initial_soc", 1.0, 0.0, 1.0, "state of charge at the start [0, 1]")
      .Double("cutoff_v", 9.0, 0.0, 100.0, "terminal voltage below which the motors stop [V]");
  return s;
}

// Keys and defaults mirror camera::CameraParams (vision/camera, docs/landing.md).
std::shared_ptr<Schema> CameraSchema() {
  auto s = std::make_shared<Schema>();
  s->Bool("enabled", false, "every UAV carries the downward camera; the engine publishes camera_frame_t")
      .Enum("trigger", "on_request", {"on_request", "always"},
            "on_request: frames only while the UAV's module has switched the camera on (the landing "
            "module does in its vision stage); always: every UAV in the air from start_s on")
      .Double("start_s", 0.0, 0.0, 1e7, "no frames before this time [s]")
      .Int("width_px", 640, 16, 4096, "image width [pixels]")
      .Int("height_px", 480, 16, 4096, "image height [pixels]")
      .Double("hfov_deg", 45.0, 5.0, 120.0, "horizontal field of view [deg] (square pixels)")
      .Double("rate_hz", 15.0, 0.1, 100.0, "frame rate [Hz]")
      .Vec3("mount_m", std::array<double, 3>{0, 0, 0}, "camera centre in the body frame, FLU [m]")
      .Double("noise_sigma_grey", 2.0, 0.0, 50.0, "additive Gaussian read noise [grey levels of 255]")
      .Double("blur_sigma_px", 0.6, 0.0, 10.0, "Gaussian blur of optics and motion [pixels]")
      .Double("exposure_step", 0.03, 0.0, 1.0, "per-frame step of the log exposure gain random walk")
      .Double("exposure_max_log", 0.3, 0.0, 2.0, "bound of |log exposure gain|")
      .Bool("shadow", false, "draw the UAV's shadow on the ground and pads")
      .Double("shadow_radius_m", 0.35, 0.0, 10.0, "radius of the shadow disc [m]")
      .Double("shadow_factor", 0.45, 0.0, 1.0, "brightness multiplier inside the shadow")
      .Double("sun_elevation_deg", 60.0, 1.0, 90.0, "sun elevation above the horizon [deg]")
      .Double("sun_azimuth_deg", 135.0, -360.0, 360.0, "sun direction on the ground, CCW from east [deg]");
  return s;
}

std::shared_ptr<Schema> EngineSchema() {
  auto s = std::make_shared<Schema>();
  s->Enum("vehicle", "quad_x", {"quad_x", "hexa_x"},
          "airframe: quad_x (1.5 kg Iris) or hexa_x (thesis hexacopter); docs/engine.md")
      .Double("physics_hz", 250.0, 10.0, 10000.0, "physics rate inside each exchange step [Hz]")
      .Double("max_speed_mps", 15.0, 0.1, 30.0, "horizontal speed limit [m/s]")
      .Double("climb_mps", 2.5, 0.1, 10.0, "climb rate limit [m/s]")
      .Double("descent_mps", 1.5, 0.1, 10.0, "descent rate limit [m/s]")
      .Double("accel_mps2", 2.5, 0.1, 10.0, "horizontal acceleration limit [m/s^2]")
      .Bool("control_on_estimate", true, "autopilots fly on the GNSS/baro estimate (false: on truth)")
      .Double("crash_speed_mps", 3.0, 0.1, 100.0, "impact speed above which a contact is a crash [m/s]")
      .Double("near_miss_m", 5.0, 0.0, 1000.0, "pairs closer than this count as near misses [m]")
      .Map("sensors", SensorsSchema(), "GNSS, barometer and velocity errors")
      .Map("wind", WindSchema(), "mean wind and turbulence")
      .Map("battery", BatterySchema(), "battery pack of every UAV")
      .Map("camera", CameraSchema(), "downward camera of every UAV (vision landing, docs/landing.md)");
  return s;
}

// A landing pad (fiducial::SideBySidePad): AprilTag tag36h11 markers in a row,
// the smallest centred on the landing point; tag ids are given out in list order.
std::shared_ptr<Schema> PadSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("x_m", std::nullopt, -1e7, 1e7, "landing point, east [m]")
      .Double("y_m", std::nullopt, -1e7, 1e7, "landing point, north [m]")
      .Double("z_m", 0.0, -1e4, 1e5, "height of the pad surface [m]")
      .Double("heading_deg", 0.0, -360.0, 360.0, "rotation of the pad, CCW from east [deg]")
      .Enum("layout", "two_marker", {"two_marker", "three_marker"},
            "two_marker: the thesis's big + small marker; three_marker: plus a tiny marker at the "
            "landing point, seen down to 0.3 m (docs/landing.md)")
      .Double("big_size_m", 0.56, 0.01, 10.0, "big marker's border edge [m] (thesis: 0.56)")
      .Double("small_size_m", 0.18, 0.01, 10.0, "small marker's border edge [m] (thesis: 0.18)")
      .Double("tiny_size_m", 0.06, 0.01, 10.0, "three_marker: tiny marker's border edge [m]")
      .Double("gap_m", 0.04, 0.0, 10.0, "white between neighbouring markers' outer rings [m]");
  return s;
}

std::shared_ptr<Schema> WorldSchema() {
  auto s = std::make_shared<Schema>();
  s->Path("dem", "terrain: ESRI ASCII grid in local ENU metres (\"\" = flat ground at z 0)")
      .Path("buildings", "building footprints with heights, GeoJSON (engine collisions and netsim obstruction)")
      .Bool("buildings_wgs84", false, "building coordinates are [lon, lat] degrees around `origin`")
      .Double("level_height_m", 3.0, 0.5, 20.0, "height of one `building:levels` level [m]")
      .List("pads", PadSchema(), "landing pads (pad k = the k-th entry), seen by engine.camera");
  return s;
}

std::shared_ptr<Schema> FaultSchema() {
  auto s = std::make_shared<Schema>();
  s->Int("uav", std::nullopt, 0, 1e6, "UAV id")
      .Enum("kind", std::nullopt,
            {"motor_failure", "battery_depleted", "gnss_loss", "radio_off", "radio_on"},
            "what fails")
      .Double("at_s", -1.0, -1.0, 1e7, "when [s]; -1 = use near_waypoint_m")
      .Double("near_waypoint_m", -1.0, -1.0, 1e6,
              "when the UAV comes within this distance of its go-to target [m] (0 = when the go-to "
              "completes); -1 = use at_s")
      .Int("goto_index", 0, 0, 1e6,
           "near_waypoint_m: only during the UAV's N-th go-to command, counted from 1 over the run "
           "(0 = any)")
      .String("goto_module", "",
              "goto_index counts only this module's go-tos (muscop: go-to k+1 = mission waypoint "
              "k, whatever "
              "the take-off flew before; \"\" = every go-to)");
  return s;
}

// Keys and defaults mirror netsim's ChannelConfig (netsim/include/swarmsim/netsim/config.h,
// parsed by ParseChannelConfig); a netsim test checks that the two agree.
std::shared_ptr<Schema> RadioSchema() {
  auto ideal = std::make_shared<Schema>();
  ideal->Double("latency_ms", 1.0, 0.0, 1000.0, "delay from send to reception [ms]");
  auto range = std::make_shared<Schema>();
  range->Double("range_m", 800.0, 0.0, 1e6, "maximum 3-D distance of a delivery [m]")
      .Double("latency_ms", 1.0, 0.0, 1000.0, "delay of a delivery [ms]");
  auto ardusim = std::make_shared<Schema>();
  ardusim->Double("max_range_m", 1350.0, 0.0, 1e6, "100 % loss beyond [m]")
      .Bool("carrier_sensing", true, "wait while a UAV in range transmits")
      .Bool("collision_detection", true, "overlapping receptions are both lost")
      .Int("rx_buffer_bytes", 163840, 1, 1e9, "bytes that may be in reception at once")
      .Int("queue_packets", 350, 1, 1e6, "sender queue limit [packets]")
      .Double("loss_a_per_m2", 5.335e-7, 0.0, 1.0, "loss = a d^2 + b d: a [1/m^2]")
      .Double("loss_b_per_m", 3.395e-5, 0.0, 1.0, "b [1/m]");
  auto dcf = std::make_shared<Schema>();
  dcf->Enum("standard", "80211a", {"80211a", "80211p"}, "PHY: 802.11a (20 MHz) or 802.11p (10 MHz)")
      .Double("rate_mbps", 6.0, 1.5, 54.0, "OFDM data rate of every frame [Mb/s] (a: 6..54, p: 3..27)")
      .Int("mac_overhead_bytes", 36, 0, 1000, "LLC/SNAP 8 + MAC header 24 + FCS 4 [bytes]")
      .Double("tx_power_dbm", 16.0206, -50.0, 50.0, "transmit power [dBm] (ns-3: 40 mW)")
      .Double("tx_gain_dbi", 5.0, -20.0, 30.0, "transmit antenna gain [dBi] (thesis: 5 dBi)")
      .Double("rx_gain_dbi", 5.0, -20.0, 30.0, "receive antenna gain [dBi]")
      .Double("noise_figure_db", 7.0, 0.0, 30.0, "receiver noise figure [dB]")
      .Double("cca_energy_dbm", -62.0, -150.0, 0.0, "CCA energy-detection threshold [dBm]")
      .Double("preamble_detection_dbm", -82.0, -150.0, 0.0, "minimum power to synchronise on a frame [dBm]")
      .Double("sensitivity_dbm", -101.0, -150.0, 0.0, "weaker frames cannot be received [dBm]")
      .Double("interference_floor_dbm", -101.0, -200.0, 0.0, "weaker signals are ignored entirely [dBm]")
      .Int("aifsn", 2, 1, 15, "AIFS = SIFS + aifsn x slot (2 = DIFS)")
      .Int("cw_min", -1, -1, 1023, "contention window minimum (-1 = the standard's 15)")
      .Int("queue_packets", 500, 1, 1e6, "transmit queue limit [packets] (ns-3: 500)")
      .Bool("capture", false, "switch to a frame at least capture_threshold_db stronger")
      .Double("capture_threshold_db", 5.0, 0.0, 50.0, "capture margin [dB]")
      .Double("capture_window_us", 16.0, 0.0, 1000.0, "capture only within this after the first frame [us]");
  auto propagation = std::make_shared<Schema>();
  propagation
      ->Enum("model", "log_distance", {"friis", "log_distance", "two_ray_ground", "three_log_distance"},
             "path-loss model")
      .Double("frequency_hz", 5.18e9, 1e6, 1e11, "carrier frequency [Hz] (Friis, two-ray; 5.9e9 for 802.11p)")
      .Double("system_loss_db", 0.0, 0.0, 100.0, "extra Friis/two-ray loss [dB]")
      .Double("min_distance_m", 1.0, 0.0, 1e4, "shorter distances count as this [m]")
      .Double("reference_distance_m", 1.0, 0.001, 1e4, "d0 of the log-distance models [m]")
      .Double("reference_loss_db", 46.6777, 0.0, 200.0, "loss at d0 [dB] (ns-3 at 5.15 GHz)")
      .Double("exponent", 3.0, 1.0, 8.0, "log-distance exponent")
      .Double("three_log_d1_m", 200.0, 0.001, 1e6, "three-log-distance: first breakpoint [m]")
      .Double("three_log_d2_m", 500.0, 0.001, 1e6, "three-log-distance: second breakpoint [m]")
      .Double("three_log_n0", 1.9, 0.0, 10.0, "three-log-distance: exponent below d1")
      .Double("three_log_n1", 3.8, 0.0, 10.0, "three-log-distance: exponent from d1 to d2")
      .Double("three_log_n2", 3.8, 0.0, 10.0, "three-log-distance: exponent beyond d2")
      .Double("antenna_height_m", 0.0, 0.0, 100.0, "added to z for two-ray ground [m]")
      .Double("shadowing_sigma_db", 0.0, 0.0, 30.0, "log-normal shadowing std [dB] (0 = off)")
      .Double("shadowing_coherence_s", 1.0, 0.001, 1e6, "a link keeps one shadowing draw this long [s]")
      .Bool("nakagami", false, "Nakagami-m fast fading per frame")
      .Double("nakagami_d1_m", 80.0, 0.0, 1e6, "Nakagami: m0 below this distance [m]")
      .Double("nakagami_d2_m", 200.0, 0.0, 1e6, "Nakagami: m1 below this distance, m2 beyond [m]")
      .Double("nakagami_m0", 1.5, 0.5, 100.0, "Nakagami m below d1")
      .Double("nakagami_m1", 0.75, 0.5, 100.0, "Nakagami m from d1 to d2")
      .Double("nakagami_m2", 0.75, 0.5, 100.0, "Nakagami m beyond d2");
  auto buildings = std::make_shared<Schema>();
  buildings->Double("wall_loss_db", 9.0, 0.0, 100.0, "per wall crossed below the roof [dB] (Veins)")
      .Double("inside_loss_db_per_m", 0.4, 0.0, 100.0, "per metre of ray inside a building [dB/m] (Veins)")
      .Double("grid_cell_m", 50.0, 1.0, 1e4, "spatial index cell [m]");
  auto culling = std::make_shared<Schema>();
  culling->Bool("enabled", true, "skip receivers that cannot hear a frame (same results, faster)")
      .Double("grid_cell_m", 100.0, 1.0, 1e5, "node grid cell [m]")
      .Double("shadowing_sigmas", 5.0, 0.0, 20.0, "culling margin in shadowing std")
      .Double("fading_margin_db", 12.0, 0.0, 100.0, "culling margin for Nakagami fading [dB]");
  auto jammer = std::make_shared<Schema>();
  jammer->Double("x_m", 0.0, -1e7, 1e7, "position east [m]")
      .Double("y_m", 0.0, -1e7, 1e7, "position north [m]")
      .Double("z_m", 0.0, -1e4, 1e5, "position up [m]")
      .Double("tx_power_dbm", 20.0, -50.0, 60.0, "radiated noise power [dBm] (0 dBi)")
      .Double("duty_cycle", 1.0, 0.001, 1.0, "fraction of each period it is on")
      .Double("period_ms", 100.0, 0.01, 1e7, "on/off period [ms]")
      .Double("start_s", 0.0, 0.0, 1e7, "first switch-on [s]")
      .Double("stop_s", 1e9, 0.0, 1e9, "no switch-on at or after this [s]");
  auto s = std::make_shared<Schema>();
  s->Enum("model", "dcf_80211", {"ideal", "range", "ardusim_80211a", "dcf_80211"},
          "channel model: docs/netsim.md")
      .Map("ideal", ideal, "model ideal: every packet to every UAV")
      .Map("range", range, "model range: delivered within a distance")
      .Map("ardusim", ardusim, "model ardusim_80211a: the thesis's loss polynomial")
      .Map("dcf", dcf, "model dcf_80211: PHY and MAC")
      .Map("propagation", propagation, "model dcf_80211: path loss, shadowing, fading")
      .Map("buildings", buildings, "model dcf_80211: obstruction by world.buildings")
      .Map("culling", culling, "receiver culling")
      .List("jammers", jammer, "model dcf_80211: noise sources");
  return s;
}

std::shared_ptr<Schema> OutputsSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("trajectory_rate_hz", 10.0, 0.0, 10000.0,
            "rows per UAV and second in trajectories.csv (0 = none; at most one per step)")
      .Bool("lcm_log", false, "record every bus message of the run in lcm.log");
  return s;
}

std::shared_ptr<Schema> HeartbeatParams() {
  auto s = std::make_shared<Schema>();
  s->Double("takeoff_altitude_m", 20.0, 1.0, 500.0, "altitude every UAV climbs to [m]")
      .Double("period_ms", 200.0, 1.0, 60000.0, "heartbeat broadcast period [ms]")
      .Int("payload_bytes", 64, 16, 1472, "heartbeat size [bytes]")
      .Double("hover_s", 30.0, 0.0, 1e6, "time at altitude before landing [s]");
  return s;
}

std::shared_ptr<Schema> TakeoffParams() {
  auto s = std::make_shared<Schema>();
  s->Enum("air_shape", "matrix", {"linear", "circle", "matrix", "mesh", "random"},
          "air formation (ArduSim's placement rules; docs/algorithms-planning.md)")
      .Double("air_spacing_m", 20.0, 1.0, 1e4, "minimum distance between air slots [m]")
      .Int("air_groups", 1, 1, 1000,
           "> 1: the centre slot alone and the other UAVs in this many groups of air_shape around "
           "it "
           "(the split-up formation of thesis §6.3)")
      .Double("air_group_distance_m", 100.0, 1.0, 1e5,
              "air_groups > 1: distance from the centre slot to each group's first slot [m]")
      .Double("altitude_m", 30.0, 1.0, 1e4, "altitude of the air formation [m]")
      .Double("heading_deg", 0.0, -360.0, 360.0,
              "formation axis, counter-clockwise from east [deg]")
      .Enum("assignment", "kuhn_munkres", {"brute_force", "heuristic", "kuhn_munkres", "random"},
            "which UAV takes which slot (thesis ch. 4)")
      .Enum("procedure", "semi_simultaneous",
            {"sequential", "fast_sequential", "semi_simultaneous"},
            "take-off procedure (thesis 5.1)")
      .Enum("detector", "ed_cst", {"csth", "csth_rsr", "csth_dtd", "csth_rsr_dtd", "ed_cst"},
            "conflict detection between flight paths (semi-simultaneous)")
      .Enum("batching", "best", {"recursive", "dsatur", "best"},
            "grouping of conflict-free UAVs into batches")
      .Double("safety_m", 8.0, 0.1, 1000.0, "paths closer than this conflict [m] (thesis: 8 m)")
      .Double("granularity_m", 2.0, 0.01, 100.0, "CSTH sampling step [m]")
      .Double("search_range_m", 8.0, 0.0, 1000.0, "RSR altitude window [m]")
      .Double("sa1_height_m", 10.0, 0.0, 1000.0,
              "first vertical climb, above the ground position [m]")
      .Double("sa2_below_slot_m", 10.0, 0.0, 1000.0, "end of the diagonal, below the slot [m]")
      .Double("speed_mps", 5.0, 0.1, 15.0, "speed of the diagonal and final legs [m/s]")
      .Double("beacon_period_ms", 200.0, 10.0, 10000.0,
              "repetition period of every take-off message [ms]")
      .Double("discovery_timeout_s", 20.0, 0.1, 1e5,
              "plan with the UAVs heard so far after this [s]")
      .String("next_module", "", "module the UAVs are handed to in their slots (\"\" = stay)");
  return s;
}

// Terrain following inside a MUSCOP mission (thesis §7.2; docs/terrain.md).
std::shared_ptr<Schema> TerrainFollowingSchema() {
  auto s = std::make_shared<Schema>();
  s->Bool("enabled", false,
          "fly every leg on velocity commands that hold each waypoint's up_m above the ground of world.dem")
      .Double("period_ms", 200.0, 10.0, 10000.0, "T_s: velocity update period [ms] (thesis: 200 ms)")
      .Double("kp", 1.5, 0.0, 100.0, "K_p: proportional gain on the altitude error [1/s] (thesis: 1.5)")
      .Double("kd", 1.9, 0.0, 100.0, "K_d: derivative gain [-] (thesis: 1.9)")
      .Double("max_vertical_mps", 5.0, 0.1, 10.0, "max_v_ver: vertical speed limit [m/s] (thesis: 5)")
      .Double("max_horizontal_mps", 15.0, 0.1, 30.0, "max_v_hor: speed toward the waypoint [m/s] (thesis: 15)")
      .Double("stop_fraction", 0.9, 0.0, 1.0, "horizontal speed 0 while |v_z| > this x max_vertical_mps (thesis: 0.9)")
      .Double("look_ahead_m", 8.0, 0.0, 1000.0, "reference altitude from the DEM this far ahead [m] (thesis: 8 rural, 4 mountain)")
      .Double("brake_decel_mps2", 2.5, 0.1, 20.0, "approach: speed <= sqrt(2 a d) so that the UAV stops at the waypoint [m/s^2]");
  return s;
}

std::shared_ptr<Schema> MuscopParams() {
  auto waypoint = std::make_shared<Schema>();
  waypoint->Double("east_m", 0.0, -1e7, 1e7, "waypoint_frame enu: east of the origin [m]")
      .Double("north_m", 0.0, -1e7, 1e7, "waypoint_frame enu: north of the origin [m]")
      .Double("up_m", 30.0, -1e4, 1e5, "waypoint_frame enu: above the origin [m]")
      .Double("lat_deg", 0.0, -90.0, 90.0, "waypoint_frame wgs84: latitude [deg]")
      .Double("lon_deg", 0.0, -180.0, 180.0, "waypoint_frame wgs84: longitude [deg]")
      .Double("alt_m", 30.0, -1e4, 1e5, "waypoint_frame wgs84: altitude above the origin [m]");
  auto s = std::make_shared<Schema>();
  s->Enum("start", "hand_over", {"hand_over", "ground"},
          "hand_over: UAVs come from the take-off module; ground: arm, discover, climb to waypoint 0 by itself")
      .Enum("waypoint_frame", "enu", {"enu", "wgs84"}, "coordinates of `waypoints`")
      .List("waypoints", waypoint, "the mission of the formation centre; the last waypoint is where it lands")
      .Path("mission_file", "the mission as a QGroundControl `QGC WPL 110` file (instead of `waypoints`)")
      .Double("speed_mps", 10.0, 0.1, 30.0, "mission speed between waypoints [m/s] (capped by engine.max_speed_mps)")
      .Double("beacon_period_ms", 200.0, 10.0, 10000.0, "period of every UAV's broadcast [ms] (thesis: 200 ms)")
      .Double("time_to_live_s", 5.0, 0.1, 1e4, "a UAV silent this long is dropped at a waypoint [s] (thesis: 5 s)")
      .Double("arrival_tolerance_m", 1.5, 0.05, 100.0, "own estimate this close to a waypoint = reached [m]")
      .Double("discovery_timeout_s", 20.0, 0.1, 1e5, "start ground: set up with the UAVs heard after this [s]")
      .Enum("land_at", "near_master", {"near_master", "own_slot"},
            "where slaves land: near their current master (thesis) or below their last waypoint")
      .Double("landing_scale", 0.2, 0.0, 1.0, "near_master: slaves land at this fraction of their offset from it")
      .Int("reconfigure_at_waypoint", -1, -1, 100000,
           "hand the swarm to reconfigure_module at this waypoint, then fly on in the new formation (-1 = never)")
      .String("reconfigure_module", "reconfig", "module that reconfigures the swarm mid-air and hands it back")
      .Map("terrain_following", TerrainFollowingSchema(), "terrain following (thesis §7.2): up_m becomes the height above the ground");
  return s;
}

// Mirrors landing::LandingParams (Tables 8.1-8.2) and the module's flight plan.
std::shared_ptr<Schema> LandingParams() {
  auto s = std::make_shared<Schema>();
  s->Enum("strategy", "adaptive", {"gps", "static", "adaptive"},
          "gps: land on the pad's coordinates (baseline); static: Algorithm 8.1; adaptive: Algorithm 8.2")
      .Enum("start", "ground", {"ground", "hand_over"},
            "ground: arm and climb to altitude_m; hand_over: the UAV comes in the air from another module")
      .Int("pad", -1, -1, 1e6, "pad (world.pads index) every UAV lands on; -1 = UAV i on pad i")
      .Double("altitude_m", 20.0, 1.0, 1000.0, "approach altitude above the pad [m] (thesis: 20)")
      .Double("speed_mps", 5.0, 0.1, 15.0, "approach speed [m/s]")
      .Double("quad_decimate", 1.0, 1.0, 4.0,
              "AprilTag quad_decimate high up (2: 4x faster, reliable only below ~10 m)")
      .Double("low_quad_decimate", 2.0, 1.0, 4.0, "AprilTag quad_decimate below low_below_m")
      .Double("low_below_m", 10.0, 0.0, 1000.0, "height above the pad where low_quad_decimate starts [m]")
      .Double("z1_m", 0.30, 0.05, 5.0, "Table 8.1 z1: below it the flight controller lands [m]")
      .Double("z2_m", 13.0, 0.5, 100.0, "Table 8.1 z2: above it alpha_high_deg applies [m]")
      .Double("alpha_high_deg", 20.0, 1.0, 60.0, "Table 8.1: virtual border angle above z2 [deg]")
      .Double("alpha_low_deg", 10.0, 1.0, 60.0, "Table 8.1: virtual border angle at or below z2 [deg]")
      .Double("v1", 0.15, 0.0, 1.0, "Table 8.2: horizontal speed farther than 1 m [fraction of full scale]")
      .Double("v2", 0.05, 0.0, 1.0, "Table 8.2: horizontal speed within 1 m [fraction]")
      .Double("v3", 0.10, 0.0, 1.0, "Table 8.2: descent speed at or below 6 m [fraction]")
      .Double("abort_after_s", 30.0, 1.0, 1e4, "no marker this long: GPS landing [s] (thesis: 30)")
      .Double("horizontal_full_scale_mps", 5.0, 0.1, 30.0, "speed of 100 % roll/pitch [m/s]")
      .Double("vertical_full_scale_mps", 1.5, 0.1, 10.0, "speed of 100 % descent [m/s]")
      .Double("handover_below_m", -1.0, -1.0, 10.0,
              "below this and within handover_radius_m the flight controller lands [m]; -1 = auto: "
              "0 if the pad's smallest marker fits the view at z1 (three_marker), else 0.6")
      .Double("handover_radius_m", 0.06, 0.0, 10.0, "centred enough to hand over low down [m]")
      .Bool("trace_frames", false, "log a landing_frame event per camera frame (for the figures)");
  return s;
}

std::shared_ptr<Schema> ReconfigParams() {
  auto s = std::make_shared<Schema>();
  s->Enum("shape", "mesh", {"linear", "circle", "matrix", "mesh", "random"},
          "the new formation, centred on the swarm's centroid (docs/reconfig.md)")
      .Double("spacing_m", 10.0, 1.0, 1e4, "minimum distance between the new slots [m]")
      .Double("heading_deg", 0.0, -360.0, 360.0, "new formation axis, counter-clockwise from east [deg]")
      .Enum("approach", "D", {"A", "B", "C", "D"},
            "thesis 7.1.2: A random slots, B random + layers, C KMA, D KMA + layers")
      .Int("sectors", 3, 1, 1000, "direction sectors, one altitude layer each (Algorithm 7.1)")
      .Double("sector_offset_m", 5.0, 0.1, 1000.0, "altitude step between layers [m] (thesis: 5 m)")
      .Double("speed_mps", 5.0, 0.1, 30.0, "Move_XY speed [m/s]")
      .Double("vertical_speed_mps", 2.0, 0.1, 10.0, "Move_Z and Move_Z_Initial speed [m/s] (thesis: 2 m/s)")
      .Double("arrival_tolerance_m", 1.0, 0.05, 100.0, "own estimate this close to a stage target = reached [m]")
      .Double("collision_distance_m", 5.0, 0.1, 1000.0, "planned pairs closer than this are potential collisions [m]")
      .Double("beacon_period_ms", 200.0, 10.0, 10000.0, "repetition period of every message [ms]")
      .Double("trigger_time_s", 0.0, 0.0, 1e7, "the master starts the analysis no earlier than this [s]")
      .Enum("trigger", "time", {"time", "command"},
            "time: at trigger_time_s; command: also not before a \"reconfigure\" command on the bus "
            "(from a module: python, docs/reconfig.md)")
      .String("next_module", "", "module the UAVs are handed to in their new slots (\"\" = land there)");
  return s;
}

std::shared_ptr<Schema> PythonParams() {
  auto s = std::make_shared<Schema>();
  s->String("script", std::nullopt,
            "the agent module: a .py file (relative to the scenario file) or a dotted module name");
  Field args = MakeField("args", Kind::kAny, "free-form map handed to the script as `context.args`");
  args.default_value = YAML::Node(YAML::NodeType::Map);
  s->Add(std::move(args));
  return s;
}

std::shared_ptr<Schema> ModuleHeader(const std::string& module) {
  auto s = std::make_shared<Schema>();
  s->Enum("module", std::nullopt, KnownModules(), "algorithm module (program swarmsim-<module>)")
      .String("name", module, "participant name in logs and run.json (default: the module)");
  return s;
}

std::shared_ptr<Schema> ModuleSchema(const YAML::Node& entry) {
  std::string module;
  if (entry.IsMap() && entry["module"] && entry["module"].IsScalar()) module = entry["module"].Scalar();
  auto s = ModuleHeader(module);
  if (module == "heartbeat") {
    s->Map("params", HeartbeatParams(), "module parameters");
  } else if (module == "takeoff") {
    s->Map("params", TakeoffParams(), "module parameters");
  } else if (module == "muscop") {
    s->Map("params", MuscopParams(), "module parameters");
  } else if (module == "landing") {
    s->Map("params", LandingParams(), "module parameters (docs/landing.md)");
  } else if (module == "reconfig") {
    s->Map("params", ReconfigParams(), "module parameters");
  } else if (module == "python") {
    s->Map("params", PythonParams(), "module parameters (run by `python -m swarmsim.module`)");
  } else {
    // The module itself is wrong (reported); its parameters cannot be checked.
    Field params = MakeField("params", Kind::kAny, "module parameters");
    params.default_value = YAML::Node(YAML::NodeType::Map);
    s->Add(std::move(params));
  }
  return s;
}

Schema MakeScenarioSchema() {
  Schema s;
  s.String("name", "", "scenario name, for humans")
      .Int("seed", 1, 0, 9.2e18, "seed of every random stream of the run")
      .Double("duration_s", 60.0, 0.001, 1e7, "simulated time to run [s]")
      .Map("cosim", CosimSchema(), "co-simulation lockstep")
      .Map("origin", OriginSchema(), "geodetic origin of the local ENU frame")
      .Map("uavs", UavsSchema(), "the swarm on the ground")
      .Map("world", WorldSchema(), "terrain and buildings, shared by engine and netsim")
      .Map("engine", EngineSchema(), "physics")
      .Map("radio", RadioSchema(), "radio channel (netsim)")
      .Map("outputs", OutputsSchema(), "what the run writes")
      .List("faults", FaultSchema(), "faults to inject (engine: motor, battery, GNSS; netsim: radio)");
  Field modules = MakeField("modules", Kind::kList, "algorithm modules, one participant each");
  modules.default_value = YAML::Node(YAML::NodeType::Sequence);
  modules.select = ModuleSchema;
  s.Add(std::move(modules));
  return s;
}

}  // namespace

std::vector<std::string> KnownModules() {
  return {"heartbeat", "landing", "muscop", "python", "reconfig", "takeoff"};
}

std::shared_ptr<Schema> ModuleEntrySchema(const std::string& module) {
  YAML::Node entry;
  entry["module"] = module;
  return ModuleSchema(entry);
}

std::string ScenarioMarkdown() {
  std::string text =
      "# Scenario reference\n\n"
      "A scenario is a YAML file. Every key is optional unless marked required; `swarmsim validate`\n"
      "rejects unknown keys, wrong types and out-of-range values with `file:line: key: problem`, and\n"
      "`swarmsim run` writes the scenario with every default filled in to `scenario.resolved.yaml`.\n"
      "Units are in the key names (`_m`, `_s`, `_ms`, `_hz`, `_mps`, ...); positions are local ENU\n"
      "metres from the origin.\n\n"
      "This page is generated by `swarmsim schema` (a test checks that it is current).\n";
  text += SchemaTables(ScenarioSchema(), "");
  for (const std::string& module : KnownModules()) {
    text += "\n## Module `" + module + "`\n" + SchemaTables(*ModuleEntrySchema(module), "modules[] (module: " + module + ")");
  }
  return text;
}

const Schema& ScenarioSchema() {
  static const Schema schema = MakeScenarioSchema();
  return schema;
}

}  // namespace swarmsim::scenario
