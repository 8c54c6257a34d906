#include "learning/a3c3/trainer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <fstream>
#include <mutex>
#include <numeric>
#include <ostream>
#include <thread>

#include "core/logging/logging.hpp"
#include "learning/a3c3/training_error.hpp"
#include "learning/a3c3/worker.hpp"
#include "learning/io/checkpoint.hpp"
#include "learning/io/metrics_csv.hpp"
#include "learning/io/policy_export.hpp"

namespace ssl::learning {

namespace {

constexpr std::uint64_t kInitStream = 0x1417;
constexpr std::size_t kWindow = 100;

std::string clock_text(double seconds) {
  const auto s = static_cast<long long>(seconds < 0 ? 0 : seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

// Everything the workers share besides the parameters, behind one mutex (taken once per
// episode, so it costs nothing next to an episode).
struct RunState {
  std::mutex mutex;
  std::condition_variable changed;
  std::int64_t claimed = 0;  // episodes started or finished
  std::int64_t episodes = 0;
  std::int64_t env_steps = 0;
  std::vector<std::int64_t> worker_episodes;
  std::deque<double> recent;
  int running = 0;
  bool stop = false;
  std::exception_ptr error;

  double mean_recent() const {
    return recent.empty() ? 0.0 : std::accumulate(recent.begin(), recent.end(), 0.0) / static_cast<double>(recent.size());
  }
};

}  // namespace

A3c3EnvSizes env_sizes(const envs::EnvSpec& spec) {
  return {spec.observation_size, spec.central_observation_size, spec.num_actions, spec.num_senders, spec.num_agents};
}

std::string observation_layout(const envs::EnvSpec& spec) {
  return spec.name + " agents=" + std::to_string(spec.num_agents) + " obs=" + std::to_string(spec.observation_size) +
         " central=" + std::to_string(spec.central_observation_size) + " actions=" + std::to_string(spec.num_actions) +
         " senders=" + std::to_string(spec.num_senders);
}

envs::EnvParams env_params(const Experiment& e) {
  envs::EnvParams p;
  for (const auto& [name, value] : e.env_params) p.set(name, envs::ParamValue{value});
  return p;
}

TrainingReport train(const Experiment& e, const envs::EnvRegistry& registry, const TrainerOptions& options) {
  const auto log = core::logger("learning");
  const auto start = std::chrono::steady_clock::now();
  const auto params = env_params(e);
  auto probe = registry.make(e.env_name, params);
  const envs::EnvSpec spec = probe->spec();
  const A3c3Model model(env_sizes(spec), e.a3c3);
  const std::string layout = observation_layout(spec);

  std::filesystem::create_directories(e.output_dir);
  const auto ckpt_path = e.output_dir / "checkpoint.ckpt";
  const std::string resolved = experiment_to_xml(e);
  {
    std::ofstream x(e.output_dir / "experiment.xml", std::ios::trunc);
    x << resolved;
    if (!x) throw std::runtime_error((e.output_dir / "experiment.xml").string() + ": cannot write");
  }

  std::vector<float> initial(model.parameter_count());
  Rng init_rng = Rng::derive(e.seed, kInitStream);
  model.initialize<float>(init_rng, initial);
  SharedParameters global(std::move(initial), e.a3c3.adam, e.sharing);

  RunState state;
  state.worker_episodes.assign(static_cast<std::size_t>(e.workers), 0);
  if (options.resume_from) {
    const Checkpoint c = read_checkpoint(*options.resume_from);
    if (c.kind != CheckpointKind::kTraining) {
      throw CheckpointError(options.resume_from->string() + ": a policy file has no optimizer state to resume from");
    }
    if (c.observation_layout != layout || c.optimizer.params.size() != model.parameter_count()) {
      throw CheckpointError(options.resume_from->string() + ": made for '" + c.observation_layout + "' with " +
                            std::to_string(c.optimizer.params.size()) + " parameters, this experiment builds '" +
                            layout + "' with " + std::to_string(model.parameter_count()));
    }
    // Equal parameter counts do not make equal networks (critic_inputs 1 and 2 can give the
    // same critic width): the critic's inputs must be the ones it was trained on.
    const A3c3Config was = parse_experiment(c.experiment_xml, options.resume_from->string()).a3c3;
    if (critic_inputs_code(was) != critic_inputs_code(e.a3c3)) {
      throw CheckpointError(options.resume_from->string() + ": its critic was trained with critic_inputs " +
                            std::to_string(critic_inputs_code(was)) + ", this experiment asks for " +
                            std::to_string(critic_inputs_code(e.a3c3)));
    }
    if (c.worker_episodes.size() != state.worker_episodes.size()) {
      throw CheckpointError(options.resume_from->string() + ": written by a run with " +
                            std::to_string(c.worker_episodes.size()) + " workers, this one has " +
                            std::to_string(e.workers));
    }
    global.restore(c.optimizer);
    state.episodes = state.claimed = c.episodes;
    state.env_steps = c.env_steps;
    state.worker_episodes = c.worker_episodes;
    state.recent.assign(c.recent_returns.begin(), c.recent_returns.end());
    log->info("resuming {} from {} at episode {}, {} env steps", e.name, options.resume_from->string(), c.episodes,
              c.env_steps);
  }
  MetricsCsv metrics(e.output_dir / "metrics.csv", state.episodes, spec.metric_names);
  const std::int64_t steps_at_start = state.env_steps;

  auto checkpoint = [&](const std::filesystem::path& path) {
    Checkpoint c;
    c.experiment_xml = resolved;
    c.observation_layout = layout;
    c.episodes = state.episodes;
    c.env_steps = state.env_steps;
    c.worker_episodes = state.worker_episodes;
    c.recent_returns.assign(state.recent.begin(), state.recent.end());
    c.optimizer = global.snapshot();
    write_checkpoint(path, c);
  };
  auto budget_left = [&] {
    return (e.budget_episodes == 0 || state.claimed < e.budget_episodes) &&
           (e.budget_env_steps == 0 || state.env_steps < e.budget_env_steps);
  };

  std::vector<std::unique_ptr<A3c3Worker>> workers;
  for (int w = 0; w < e.workers; ++w) {
    workers.push_back(std::make_unique<A3c3Worker>(model, e.a3c3, w == 0 ? std::move(probe) : registry.make(e.env_name, params),
                                                   global, w, e.seed));
  }

  auto work = [&](A3c3Worker& worker) {
    const auto w = static_cast<std::size_t>(worker.id());
    try {
      while (true) {
        std::int64_t index, steps;
        {
          std::lock_guard lock(state.mutex);
          if (state.stop || !budget_left()) break;
          ++state.claimed;
          index = state.worker_episodes[w];
          steps = state.env_steps;
        }
        const EpisodeSummary s = worker.run_episode(index, steps);
        std::lock_guard lock(state.mutex);
        ++state.episodes;
        state.env_steps += s.steps;
        state.worker_episodes[w] = index + 1;
        state.recent.push_back(s.episode_return);
        if (state.recent.size() > kWindow) state.recent.pop_front();
        metrics.write({state.episodes, worker.id(), index, state.env_steps, state.mean_recent(), s});
        if (e.checkpoint_every > 0 && state.episodes % e.checkpoint_every == 0) {
          checkpoint(ckpt_path);
        }
      }
    } catch (...) {
      std::lock_guard lock(state.mutex);
      if (!state.error) state.error = std::current_exception();
      state.stop = true;
    }
    std::lock_guard lock(state.mutex);
    --state.running;
    state.changed.notify_all();
  };

  auto seconds_since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto budget_fraction = [&] {
    double f = 0.0;
    if (e.budget_episodes > 0) f = std::max(f, static_cast<double>(state.episodes) / static_cast<double>(e.budget_episodes));
    if (e.budget_env_steps > 0) f = std::max(f, static_cast<double>(state.env_steps) / static_cast<double>(e.budget_env_steps));
    return f;
  };
  const double start_fraction = budget_fraction();
  auto progress_line = [&] {
    const double elapsed = seconds_since_start();
    const double fraction = budget_fraction();
    const double rate = static_cast<double>(state.env_steps - steps_at_start) / std::max(elapsed, 1e-9);
    // The ETA extrapolates this invocation's pace (a resumed run started at start_fraction).
    const double done_here = fraction - start_fraction;
    const double eta = done_here > 0 && fraction < 1 ? elapsed * (1 - fraction) / done_here : 0.0;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s | episodes %lld | env steps %lld | %.0f steps/s | mean return (100) %.4g | elapsed %s | ETA %s",
                  e.name.c_str(), static_cast<long long>(state.episodes), static_cast<long long>(state.env_steps), rate,
                  state.mean_recent(), clock_text(elapsed).c_str(), clock_text(eta).c_str());
    return std::string(buf);
  };

  state.running = e.workers;
  std::vector<std::thread> threads;
  if (e.workers == 1) {
    // The synchronous mode: the worker runs on a thread of its own too, so that the progress
    // line keeps ticking; nothing else touches the parameters, so it is bit-reproducible.
    threads.emplace_back(work, std::ref(*workers[0]));
  } else {
    for (auto& w : workers) threads.emplace_back(work, std::ref(*w));
  }
  {
    std::unique_lock lock(state.mutex);
    while (state.running > 0) {
      state.changed.wait_for(lock, std::chrono::duration<double>(options.progress_interval_s));
      if (options.progress != nullptr) {
        *options.progress << (options.progress_overwrites ? "\r" : "") << progress_line()
                          << (options.progress_overwrites ? "" : "\n") << std::flush;
      }
    }
  }
  for (auto& t : threads) t.join();
  if (options.progress != nullptr && options.progress_overwrites) *options.progress << '\n';
  if (state.error) {
    log->error("stopped at episode {}; {} holds the last good checkpoint", state.episodes, ckpt_path.string());
    std::rethrow_exception(state.error);
  }
  checkpoint(ckpt_path);
  {
    const PolicyProvenance provenance{spec.name, static_cast<std::uint32_t>(spec.observation_version), resolved,
                                      state.episodes, state.env_steps};
    const auto trained = global.snapshot().params;
    if (auto w = write_policy_file(e.output_dir / "policy.pol", export_policy(model, trained, provenance)); !w) {
      throw CheckpointError(w.error().message);
    }
  }
  TrainingReport report{state.episodes, state.env_steps, seconds_since_start(), state.mean_recent()};
  log->info("{}: {} episodes, {} env steps in {:.1f} s, mean return over the last {} episodes {:.4g}", e.name,
            report.episodes, report.env_steps, report.seconds, state.recent.size(), report.mean_return_100);
  return report;
}

}  // namespace ssl::learning
