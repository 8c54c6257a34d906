#pragma once
// The metrics CSV of a run: one row per finished episode, flushed as it is written so that a
// running or crashed run can be plotted. It holds no wall-clock values, so that two
// single-worker runs with one seed write identical files (the determinism test compares them).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "learning/a3c3/worker.hpp"

namespace ssl::learning {

struct MetricsRow {
  std::int64_t episode = 0;  // over all workers, 1-based
  int worker = 0;
  std::int64_t worker_episode = 0;
  std::int64_t env_steps = 0;  // over all workers, after this episode
  double mean_return_100 = 0.0;
  EpisodeSummary summary;
};

class MetricsCsv {
 public:
  static constexpr const char* kHeader =
      "episode,worker,worker_episode,env_steps,steps,return,mean_return_100,terminated,truncated,updates,"
      "policy_loss,value_loss,entropy,comm_loss,mean_value";

  // Starts a new file, or (resume) keeps the header and the first `keep_rows` rows of an existing
  // one and appends after them. Throws std::runtime_error when the file cannot be written. The
  // env's own counters follow kHeader's columns, one "env_<name>" column each.
  MetricsCsv(const std::filesystem::path& path, std::int64_t keep_rows,
             const std::vector<std::string>& env_metric_names = {});
  void write(const MetricsRow& row);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace ssl::learning
