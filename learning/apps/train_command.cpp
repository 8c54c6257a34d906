#include "learning/apps/train_command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/logging/log_options.hpp"
#include "learning/a3c3/trainer.hpp"

namespace ssl::learning {

int train_command(int argc, char** argv, const envs::EnvRegistry& registry) {
  CLI::App app{"Trains A3C3 on a registered environment, as an experiment file describes."};
  std::string experiment_file;
  std::vector<std::string> overrides;
  std::string resume;
  bool quiet = false;
  core::LogSettings log_settings;
  app.add_option("experiment", experiment_file, "the experiment file (XML, see learning/schemas/experiment.xsd)")
      ->required()
      ->type_name("EXPERIMENT.xml");
  app.add_option("--set", overrides, "override a value: element.attribute=value or env.param.NAME=value")
      ->type_name("KEY=VALUE");
  app.add_option("--resume", resume, "continue from this checkpoint.ckpt")->type_name("CHECKPOINT");
  app.add_flag("--quiet", quiet, "no progress line");
  core::add_log_options(app, log_settings);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    core::configure_logging(log_settings);
    const Experiment experiment = load_experiment(experiment_file, overrides);
    TrainerOptions options;
    if (!quiet) {
      options.progress = &std::cerr;
      options.progress_overwrites = ::isatty(STDERR_FILENO) != 0;
      options.progress_interval_s = options.progress_overwrites ? 0.5 : 10.0;
    }
    if (!resume.empty()) options.resume_from = resume;
    const TrainingReport r = train(experiment, registry, options);
    std::cout << experiment.name << ": " << r.episodes << " episodes, " << r.env_steps << " env steps, "
              << r.seconds << " s, mean return over the last 100 episodes " << r.mean_return_100 << "\n"
              << "output in " << experiment.output_dir.string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "ssl-train: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace ssl::learning
