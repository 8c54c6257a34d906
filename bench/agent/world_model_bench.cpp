// Per-cycle cost of the agent's world model on messages captured from rcssserver3d 0.7.3:
// decode + kinematics + IMU + localization + ball filter + players, cycle by cycle as the server
// sends them (a See every third cycle, protocol.md 4). The decode-only pass over the same bytes
// is the baseline in the same run. Prints median, p99 and max per cycle kind, in wall time and
// in this thread's CPU time: on a loaded machine the wall-time tail is mostly preemption, which
// the CPU-time figures leave out.
// Run: build/<preset>/bench/agent/bench_world_model [cycles]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "agent/kinematics/forward_kinematics.hpp"
#include "agent/world/world_model.hpp"
#include "server_bridge/percept/percept_decoder.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::chrono::nanoseconds thread_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

std::string golden(const std::string& name) {
  std::ifstream in(std::string(SSL_TEST_FIXTURES) + "/rcssserver3d-0.7.3/messages/" + name + ".sexp", std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "missing fixture %s\n", name.c_str());
    std::exit(1);
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Stats {
  std::vector<double> us;
  template <class D>
  void add(D d) { us.push_back(std::chrono::duration<double, std::micro>(d).count()); }
  double quantile(double q) {
    std::sort(us.begin(), us.end());
    return us[std::min(us.size() - 1, static_cast<std::size_t>(q * static_cast<double>(us.size())))];
  }
  void print(const char* what) {
    if (us.empty()) return;
    const double med = quantile(0.5), p99 = quantile(0.99), mx = us.back();
    std::printf("%-44s %8zu cycles  median %8.1f us  p99 %8.1f us  max %8.1f us\n", what, us.size(), med, p99, mx);
  }
};

// One agent's stream: its See message, then two cycles without vision.
struct Stream {
  const char* name;
  int type;
  const char* team;
  std::vector<std::string> cycle;
};

void run(const Stream& s, int cycles) {
  const auto& model = ssl::server_bridge::nao_model(s.type);
  ssl::server_bridge::PerceptDecoder decoder;
  ssl::server_bridge::Percept percept;
  ssl::agent::WorldModel wm(model, s.team);
  Stats decode_only, full_vision, full_plain, all, cpu_vision, cpu_plain;
  // Warm-up, so that the first fix and allocations are out of the figures.
  for (int i = 0; i < 30; ++i) {
    decoder.decode(s.cycle[static_cast<std::size_t>(i) % s.cycle.size()], percept);
    wm.update(percept);
  }
  for (int i = 0; i < cycles; ++i) {
    const std::string& msg = s.cycle[static_cast<std::size_t>(i) % s.cycle.size()];
    auto t0 = Clock::now();
    decoder.decode(msg, percept);
    auto t1 = Clock::now();
    decode_only.add(t1 - t0);
  }
  for (int i = 0; i < cycles; ++i) {
    const std::string& msg = s.cycle[static_cast<std::size_t>(i) % s.cycle.size()];
    const auto c0 = thread_cpu_now();
    auto t0 = Clock::now();
    decoder.decode(msg, percept);
    const auto& w = wm.update(percept);
    auto t1 = Clock::now();
    const auto c1 = thread_cpu_now();
    (w.vision_this_cycle ? full_vision : full_plain).add(t1 - t0);
    (w.vision_this_cycle ? cpu_vision : cpu_plain).add(c1 - c0);
    all.add(t1 - t0);
  }
  std::printf("\n%s (type %d), final pose (%.2f, %.2f), localization quality %.2f\n", s.name, s.type,
              wm.state().self.pose.position.x(), wm.state().self.pose.position.y(), wm.state().self.localization_quality);
  decode_only.print("baseline: decode only, every cycle");
  full_vision.print("decode + world model, See cycles");
  full_plain.print("decode + world model, cycles without See");
  all.print("decode + world model, all cycles");
  cpu_vision.print("  thread CPU time, See cycles");
  cpu_plain.print("  thread CPU time, cycles without See");
}

void kinematics_only(int cycles) {
  const ssl::agent::ForwardKinematics fk(ssl::server_bridge::nao_model(4));
  ssl::agent::JointAngles q{};
  ssl::agent::BodyPoses poses;
  Stats st;
  double sink = 0;
  for (int i = 0; i < cycles; ++i) {
    q[ssl::server_bridge::index_of(ssl::server_bridge::JointId::kLKnee)] = -0.001 * (i % 1000);
    auto t0 = Clock::now();
    fk.compute(q, poses);
    auto t1 = Clock::now();
    sink += poses.pose.back().translation().z();
    st.add(t1 - t0);
  }
  std::printf("\n");
  st.print("forward kinematics alone, all 27 bodies (type 4)");
  if (sink == 12345) std::printf("%f\n", sink);
}

}  // namespace

int main(int argc, char** argv) {
  const int cycles = argc > 1 ? std::atoi(argv[1]) : 30000;
  const std::string plain_left = golden("stand_both_feet_frp_R1");
  const std::string hear_left = golden("hear_teammate_L2");
  run({"L1 left, 4 landmarks, 15 lines, 2 players", 0, "TeamA",
       {golden("see_left_L1_flags_goals_ball_lines_players"), plain_left, hear_left}},
      cycles);
  run({"R1 right, 4 landmarks, 15 lines, 4 players", 0, "TeamB",
       {golden("agent_gs_unum_team_right"), golden("see_right_R1_flags_not_mirrored"), plain_left, hear_left}},
      cycles);
  const std::string t4 = golden("frp_both_feet_L4_type4");
  run({"L4 type 4 full cycle message (See every cycle)", 4, "TeamA", {t4}}, cycles / 3);
  kinematics_only(cycles);
  return 0;
}
