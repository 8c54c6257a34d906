#include "learning/io/metrics_csv.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace ssl::learning {

MetricsCsv::MetricsCsv(const std::filesystem::path& path, std::int64_t keep_rows,
                       const std::vector<std::string>& env_metric_names)
    : path_(path) {
  std::vector<std::string> kept;
  if (keep_rows > 0) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot read the metrics of the run being resumed");
    std::string line;
    std::getline(in, line);  // header
    while (static_cast<std::int64_t>(kept.size()) < keep_rows && std::getline(in, line)) kept.push_back(line);
    if (static_cast<std::int64_t>(kept.size()) < keep_rows) {
      throw std::runtime_error(path.string() + ": has " + std::to_string(kept.size()) + " rows, the checkpoint " +
                               std::to_string(keep_rows));
    }
  }
  out_.open(path, std::ios::trunc);
  if (!out_) throw std::runtime_error(path.string() + ": cannot write metrics");
  out_ << kHeader;
  for (const auto& name : env_metric_names) out_ << ",env_" << name;
  out_ << '\n';
  for (const auto& l : kept) out_ << l << '\n';
  out_.flush();
}

void MetricsCsv::write(const MetricsRow& r) {
  char buf[512];
  const auto& s = r.summary;
  std::snprintf(buf, sizeof buf, "%lld,%d,%lld,%lld,%d,%.9g,%.9g,%d,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                static_cast<long long>(r.episode), r.worker, static_cast<long long>(r.worker_episode),
                static_cast<long long>(r.env_steps), s.steps, s.episode_return, r.mean_return_100, s.terminated ? 1 : 0,
                s.truncated ? 1 : 0, s.updates, s.policy_loss, s.value_loss, s.entropy, s.comm_loss, s.mean_value);
  std::string line(buf);
  line.pop_back();  // the newline, after the env's columns
  for (const double m : s.env_metrics) {
    std::snprintf(buf, sizeof buf, ",%.9g", m);
    line += buf;
  }
  out_ << line << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(path_.string() + ": writing metrics failed");
}

}  // namespace ssl::learning
