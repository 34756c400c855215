// Real-time factor of the lockstep World (one core): sim seconds per wall second for
// 1, 4 and 10 vehicles at the default vehicle_sim_node step (0.1 s).
// Usage: sim_benchmark [--step_s 0.1] [--sim_s 36000] [--repeats 3]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "vehicle_sims/world.h"

namespace vs = vehicle_sims;

namespace {

// A mixed fleet in thesis-like roles: UUVs on a lawnmower (with dead reckoning), a USV on a
// heading command, a UAV on a rectangle, a scripted target.
vs::World makeWorld(int n) {
  vs::World w;
  for (int i = 0; i < n; ++i) {
    vs::VehicleConfig c;
    c.name = "v" + std::to_string(i);
    c.seed = static_cast<std::uint64_t>(i) + 1;
    const int kind = i % 4;
    c.initial_pose = vs::Pose{100.0 * i, 0.0, 0.0, 0.0};
    if (kind == 0 || kind == 3 || n == 1) {
      c.type = vs::VehicleType::Uuv;
      c.initial_pose.z = -10.0;
      auto& v = w.add(c);
      std::vector<vs::Waypoint> wps;
      wps.reserve(200);
      for (int k = 0; k < 200; ++k) {
        const int lane = k / 2;  // a lawnmower: two waypoints per 40 m lane
        wps.push_back(vs::Waypoint{100.0 * i + (k % 2 ? 320.0 : 0.0), 40.0 * lane, -10.0, 5.0, 0.0,
                                   static_cast<std::uint32_t>(k), false});
      }
      v.setWaypoints(wps);
    } else if (kind == 1) {
      c.type = vs::VehicleType::Usv;
      auto& v = w.add(c);
      static_cast<vs::Usv&>(v).setHeadingCommand(0.3, 1.2);
    } else {
      c.type = vs::VehicleType::Target;
      c.target.legs.push_back(vs::TargetLeg{vs::TargetLeg::Trigger::XAtLeast, 100.0 * i + 4000.0, true, 0.3, -1.0});
      w.add(c);
    }
  }
  return w;
}

double argD(int argc, char** argv, const char* key, double def) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], key) == 0) return std::atof(argv[i + 1]);
  return def;
}

}  // namespace

int main(int argc, char** argv) {
  const double step_s = argD(argc, argv, "--step_s", 0.1);
  const double sim_s = argD(argc, argv, "--sim_s", 36000.0);
  const int repeats = static_cast<int>(argD(argc, argv, "--repeats", 3));
  std::printf("sim_benchmark: step %.3f s, %.0f s simulated per run, best of %d\n", step_s, sim_s, repeats);
  std::printf("%10s %14s %16s %18s\n", "vehicles", "wall_s", "real_time_factor", "vehicle_steps/s");
  for (int n : {1, 4, 10}) {
    double best = 1e300;
    double checksum = 0.0;
    for (int r = 0; r < repeats; ++r) {
      vs::World w = makeWorld(n);
      const auto t0 = std::chrono::steady_clock::now();
      w.run(sim_s, step_s);
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
      for (const auto& v : w.vehicles()) checksum += v->truePose().x;
    }
    const double steps = sim_s / step_s * n;
    std::printf("%10d %14.4f %16.0f %18.3g   (checksum %.1f)\n", n, best, sim_s / best, steps / best, checksum);
  }
  return 0;
}
