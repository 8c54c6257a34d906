// Cost of the learner (issue #3 targets in brackets), each against a baseline measured in the
// same run. Run: build/release/bench/learning/bench_a3c3
// - one A3C3 update of the 40/80/40 networks on a 25-step Traffic segment (actor, centralized
//   critic, communicator: forward, backward, clip, Adam): time and matrix GFLOP/s, as a fraction
//   of this machine's single-core FMA peak measured first [>= 30 % of peak];
// - acting forward at batch 1 [< 1 µs for the actor];
// - training throughput in env steps/s on Navigation and Traffic with 1 and 2 workers
//   [>= 1.8x from 1 to 2], for both ways of sharing the parameters.
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "bench/learning/fma_peak.hpp"
#include "envs/poc/poc_registry.hpp"
#include "learning/a3c3/a3c3_net.hpp"
#include "learning/a3c3/message_credit.hpp"
#include "learning/a3c3/trainer.hpp"
#include "learning/nn/aligned_vector.hpp"
#include "learning/nn/grad_clip.hpp"
#include "learning/nn/softmax.hpp"
#include "learning/optim/shared_parameters.hpp"

namespace {

ssl::learning::SharingMode sharing_arg(std::int64_t a) {
  using ssl::learning::SharingMode;
  return a == 0 ? SharingMode::kHogwild : a == 1 ? SharingMode::kLocked : SharingMode::kStriped;
}
const char* sharing_name(ssl::learning::SharingMode m) {
  using ssl::learning::SharingMode;
  return m == SharingMode::kHogwild ? "hogwild" : m == SharingMode::kLocked ? "locked" : "striped";
}

using namespace ssl::learning;

double g_peak_gflops = 0.0;
std::map<std::string, double> g_steps_per_s;
std::map<std::string, double> g_cores_used;

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Traffic's sizes (envs.md 3.4): obs 4, central 7, 2 actions, S = 3; C = 5 (a3c3.md §4).
constexpr A3c3EnvSizes kTraffic{4, 7, 2, 3};

A3c3Config traffic_config() {
  A3c3Config c;
  c.comm_size = 5;
  c.gamma = 0.01;
  return c;
}

double layer_macs(const MlpShape& s, std::size_t i) { return static_cast<double>(s.linear(i).weight_count()); }
double macs(const MlpShape& s) { return static_cast<double>(s.macs_per_sample()); }

// Matrix FLOPs (2 per multiply-add) of one per-agent update, counted from the shapes: forward of
// actor and critic; the policy-only backward to the message input (a3c3.md §1.4); the full
// backward (weight gradients of every layer, input gradients of all but each trunk's first
// layer); the communicator's forward and backward over the regression entries.
double update_flops(const A3c3Model& m, int batch, int comm_batch) {
  const double fwd = macs(m.actor_trunk()) + macs(m.policy_head()) + macs(m.critic_trunk()) + macs(m.value_head());
  const double message = macs(m.policy_head()) + macs(m.actor_trunk());
  const double dx = macs(m.policy_head()) + macs(m.value_head()) + layer_macs(m.actor_trunk(), 1) +
                    layer_macs(m.critic_trunk(), 1);
  const double comm = 2 * macs(m.communicator()) + layer_macs(m.communicator(), 1);
  return 2.0 * (batch * (2 * fwd + message + dx) + comm_batch * comm);
}

Segment<float> random_segment(const A3c3Model& model, int agents, int size) {
  Segment<float> seg(model, agents, 25);
  Rng rng(3);
  auto fill = [&rng](Mat<float>& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  };
  fill(seg.observations);
  fill(seg.central);
  fill(seg.received);
  fill(seg.sent);
  for (auto& a : seg.actions) a = static_cast<int>(rng.bits() % 2);
  for (auto& r : seg.rewards) r = static_cast<float>(rng.uniform(-1, 1));
  for (auto& v : seg.values) v = static_cast<float>(rng.uniform(-1, 1));
  seg.size = size;
  return seg;
}

void BM_A3c3Update(benchmark::State& state) {
  const auto sharing = sharing_arg(state.range(0));
  const A3c3Config config = traffic_config();
  const A3c3Model model(kTraffic, config);
  AlignedFloats local(model.parameter_count());
  Rng rng(1);
  model.initialize<float>(rng, local);
  SharedParameters global(std::vector<float>(local.begin(), local.end()), config.adam, sharing);
  A3c3Net<float> net(model, 25);
  const auto seg = random_segment(model, 3, 25);
  AlignedFloats grad(model.parameter_count(), 0.0f);
  Mat<float> message_grad = Mat<float>::Zero(model.received_size(), 25);
  const Mat<float> credit = Mat<float>::Random(model.comm_size(), 25) * 0.01f;
  const auto ac = model.actor_critic_range();
  const auto cr = model.communicator_range();
  for (auto _ : state) {
    std::fill(grad.begin(), grad.end(), 0.0f);
    net.actor_critic_gradient(local, seg, 1, config, false, grad, &message_grad);
    auto acg = std::span<float>(grad).subspan(ac.offset, ac.size);
    clip_by_global_norm<float>(acg, config.clip_norm);
    global.apply(acg, ac);
    net.communicator_gradient(local, seg, 1, credit, grad);
    auto cg = std::span<float>(grad).subspan(cr.offset, cr.size);
    clip_by_global_norm<float>(cg, config.clip_norm);
    global.apply(cg, cr);
    benchmark::DoNotOptimize(grad.data());
  }
  const double flops = update_flops(model, 25, 24);
  state.counters["MFLOP/update"] = flops / 1e6;
  state.counters["GFLOP/s"] = benchmark::Counter(flops / 1e9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["params"] = static_cast<double>(model.parameter_count());
  state.SetLabel(std::string(sharing_name(sharing)) + " Adam");
}
BENCHMARK(BM_A3c3Update)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The same update without the Adam steps: what the networks themselves cost.
void BM_A3c3GradientsOnly(benchmark::State& state) {
  const A3c3Config config = traffic_config();
  const A3c3Model model(kTraffic, config);
  AlignedFloats local(model.parameter_count());
  Rng rng(1);
  model.initialize<float>(rng, local);
  A3c3Net<float> net(model, 25);
  const auto seg = random_segment(model, 3, 25);
  AlignedFloats grad(model.parameter_count(), 0.0f);
  Mat<float> message_grad = Mat<float>::Zero(model.received_size(), 25);
  const Mat<float> credit = Mat<float>::Random(model.comm_size(), 25) * 0.01f;
  for (auto _ : state) {
    std::fill(grad.begin(), grad.end(), 0.0f);
    net.actor_critic_gradient(local, seg, 1, config, false, grad, &message_grad);
    net.communicator_gradient(local, seg, 1, credit, grad);
    benchmark::DoNotOptimize(grad.data());
  }
  const double flops = update_flops(model, 25, 24);
  state.counters["GFLOP/s"] = benchmark::Counter(flops / 1e9, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_A3c3GradientsOnly)->Unit(benchmark::kMicrosecond);

// The optimizer's share of an update: clip and Adam on the actor-critic and communicator ranges.
void BM_ClipAndAdam(benchmark::State& state) {
  const auto sharing = sharing_arg(state.range(0));
  const A3c3Config config = traffic_config();
  const A3c3Model model(kTraffic, config);
  SharedParameters global(std::vector<float>(model.parameter_count(), 0.5f), config.adam, sharing);
  AlignedFloats grad(model.parameter_count(), 0.01f);
  const auto ac = model.actor_critic_range();
  const auto cr = model.communicator_range();
  for (auto _ : state) {
    auto acg = std::span<float>(grad).subspan(ac.offset, ac.size);
    clip_by_global_norm<float>(acg, config.clip_norm);
    global.apply(acg, ac);
    auto cg = std::span<float>(grad).subspan(cr.offset, cr.size);
    clip_by_global_norm<float>(cg, config.clip_norm);
    global.apply(cg, cr);
  }
  state.SetLabel(sharing_name(sharing));
}
BENCHMARK(BM_ClipAndAdam)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The actor alone at batch 1 (trunk, policy head, softmax): the acting cost of one agent.
void BM_ActorForwardBatch1(benchmark::State& state) {
  const A3c3Config config = traffic_config();
  const A3c3Model model(kTraffic, config);
  AlignedFloats params(model.parameter_count());
  Rng rng(1);
  model.initialize<float>(rng, params);
  MlpWorkspace<float> trunk(model.actor_trunk(), 1);
  MlpWorkspace<float> head(model.policy_head(), 1);
  Mat<float> probs(model.env().actions, 1);
  trunk.input().setRandom();
  const std::span<const float> p(params);
  for (auto _ : state) {
    mlp_forward<float>(model.actor_trunk(), p.subspan(model.actor_trunk_offset()), trunk, 1);
    head.input() = trunk.output();
    mlp_forward<float>(model.policy_head(), p.subspan(model.policy_head_offset()), head, 1);
    softmax_forward<float>(head.output(), probs);
    benchmark::DoNotOptimize(probs.data());
  }
  state.counters["MFLOP/s"] = benchmark::Counter(
      2.0 * (macs(model.actor_trunk()) + macs(model.policy_head())) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ActorForwardBatch1)->Unit(benchmark::kNanosecond);

// Actor and communicator at batch 1 through A3c3Net::act, as an agent on the field would run them.
void BM_ActAndMessageBatch1(benchmark::State& state) {
  const A3c3Config config = traffic_config();
  const A3c3Model model(kTraffic, config);
  AlignedFloats params(model.parameter_count());
  Rng rng(1);
  model.initialize<float>(rng, params);
  A3c3Net<float> net(model, 1);
  const Mat<float> obs = Mat<float>::Random(4, 1);
  const Mat<float> recv = Mat<float>::Random(15, 1);
  for (auto _ : state) {
    net.act(params, obs, recv, 1);
    benchmark::DoNotOptimize(net.probabilities().data());
  }
}
BENCHMARK(BM_ActAndMessageBatch1)->Unit(benchmark::kNanosecond);

// Whole training runs to a fixed budget of env steps (args: env 0 = Navigation / 1 = Traffic,
// workers, sharing 0 = hogwild / 1 = locked / 2 = striped).
void BM_TrainingThroughput(benchmark::State& state) {
  const bool traffic = state.range(0) == 1;
  const int workers = static_cast<int>(state.range(1));
  const SharingMode mode = sharing_arg(state.range(2));
  static const ssl::envs::EnvRegistry registry = ssl::envs::poc::poc_registry();
  const auto out = std::filesystem::temp_directory_path() / ("bench_a3c3_" + std::to_string(::getpid()));
  std::ostringstream x;
  x << "<experiment name=\"bench\" seed=\"1\"><env name=\"" << (traffic ? "poc/traffic" : "poc/navigation") << "\"/>"
    << "<algorithm gamma=\"" << (traffic ? "0.01" : "0.9") << "\" learning_rate=\"1e-4\" comm_size=\""
    << (traffic ? 5 : 10) << "\"/><network/><channel/><original/>"
    << "<workers count=\"" << workers << "\" sharing=\"" << sharing_name(mode) << "\"/>"
    << "<budget env_steps=\"" << (traffic ? 50000 : 500000) << "\"/>"
    << "<output dir=\"" << out.string() << "\" checkpoint_every=\"0\"/></experiment>";
  const Experiment e = parse_experiment(x.str(), "bench.xml");
  double steps = 0, seconds = 0, cpu = 0;
  for (auto _ : state) {
    const double cpu0 = process_cpu_seconds();
    const auto r = train(e, registry, {});
    cpu += process_cpu_seconds() - cpu0;
    steps += static_cast<double>(r.env_steps);
    seconds += r.seconds;
  }
  std::filesystem::remove_all(out);
  const double rate = steps / seconds;
  state.counters["env_steps/s"] = rate;
  // On a shared machine the wall-clock rate also measures the other tenants: the CPU seconds the
  // run got per wall second (2.0 = both cores) and the steps per CPU second tell them apart.
  state.counters["cores_used"] = cpu / seconds;
  state.counters["steps/cpu_s"] = steps / cpu;
  const std::string key = std::string(traffic ? "traffic" : "navigation") + "/" + sharing_name(mode);
  // The best of the repetitions: other tenants of the machine only ever slow a run down.
  const std::string slot = key + "/" + std::to_string(workers);
  if (rate > g_steps_per_s[slot]) {
    g_steps_per_s[slot] = rate;
    g_cores_used[slot] = cpu / seconds;
  }
  state.SetLabel(key + ", " + std::to_string(workers) + " worker(s)");
}
BENCHMARK(BM_TrainingThroughput)
    ->ArgsProduct({{0, 1}, {1, 2}, {0, 1, 2}})
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  g_peak_gflops = ssl::bench::measure_fma_peak_gflops();
  std::printf("FMA peak of one core (AVX2, 8 floats, measured): %.1f GFLOP/s\n", g_peak_gflops);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  // Every GFLOP/s figure is also given as a fraction of the peak measured above (both per CPU second).
  struct Reporter : benchmark::ConsoleReporter {
    void ReportRuns(const std::vector<Run>& runs) override {
      ConsoleReporter::ReportRuns(runs);
      for (const auto& r : runs) {
        const auto it = r.counters.find("GFLOP/s");
        if (it != r.counters.end() && r.aggregate_name != "stddev" && r.aggregate_name != "cv") {
          std::printf("  -> %s: %.1f GFLOP/s = %.0f %% of the FMA peak (target >= 30 %%)\n", r.benchmark_name().c_str(),
                      it->second.value, 100.0 * it->second.value / g_peak_gflops);
        }
      }
    }
  } reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // The console reporter writes through std::cout and may leave a colour code open: start the
  // summary on a clean line of its own.
  std::cout << "\x1b[0m" << std::endl;
  for (const char* env : {"navigation", "traffic"}) {
    for (const char* mode : {"hogwild", "locked", "striped"}) {
      const std::string k = std::string(env) + "/" + mode;
      if (g_steps_per_s.contains(k + "/1") && g_steps_per_s.contains(k + "/2")) {
        std::printf("training %s (best of 3 runs each): %.0f env steps/s with 1 worker, %.0f with 2: %.2fx (target >= 1.8x); "
                    "cores obtained %.2f and %.2f\n",
                    k.c_str(), g_steps_per_s[k + "/1"], g_steps_per_s[k + "/2"],
                    g_steps_per_s[k + "/2"] / g_steps_per_s[k + "/1"], g_cores_used[k + "/1"], g_cores_used[k + "/2"]);
      }
    }
  }
  benchmark::Shutdown();
  return 0;
}
