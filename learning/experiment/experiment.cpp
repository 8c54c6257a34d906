#include "learning/experiment/experiment.hpp"

#include <locale>
#include <map>
#include <sstream>

#include "core/config/xml_document.hpp"

namespace ssl::learning {

std::string_view experiment_xsd();  // embedded learning/schemas/experiment.xsd

namespace {

// Every attribute the schema defines below the root, in document order; with the root's name
// and seed and the env's params, these are the keys of `--set`.
struct Key {
  const char* element;
  const char* attribute;
};
// clang-format off
constexpr Key kKeys[] = {
    {"algorithm", "name"},        {"algorithm", "gamma"},          {"algorithm", "learning_rate"},
    {"algorithm", "comm_size"},   {"algorithm", "n_step"},         {"algorithm", "entropy_coef"},
    {"algorithm", "entropy_coef_final"},                           {"algorithm", "entropy_anneal_steps"},
    {"algorithm", "value_coef"},  {"algorithm", "clip_norm"},      {"algorithm", "adam_beta1"},
    {"algorithm", "adam_beta2"},  {"algorithm", "adam_epsilon"},   {"algorithm", "critic_inputs"},
    {"network", "comm_hidden"},
    {"network", "hidden1"},       {"network", "hidden2"},          {"network", "activation"},
    {"channel", "noise"},         {"channel", "delivery_failure"}, {"channel", "jumble"},
    {"original", "credit_map"},   {"original", "carry_training"},  {"original", "timeout_terminal"},
    {"original", "pooled_update"}, {"workers", "count"},           {"workers", "sharing"},
    {"budget", "env_steps"},      {"budget", "episodes"},          {"output", "dir"},
    {"output", "checkpoint_every"},
};
// clang-format on
constexpr const char* kElements[] = {"algorithm", "network", "channel", "original", "workers", "budget", "output"};

// The document's values as text, keyed "element.attribute" ("name", "seed" for the root,
// "env.name", "env.param.X").
struct Values {
  std::map<std::string, std::string> by_key;
  std::vector<std::string> env_param_order;
};

Values read_values(const core::XmlElement& root) {
  Values v;
  v.by_key["name"] = root.attribute("name");
  v.by_key["seed"] = root.attribute("seed");
  const auto env = root.child("env");
  v.by_key["env.name"] = env.attribute("name");
  for (const auto& p : env.children("param")) {
    const auto name = p.attribute("name");
    v.by_key["env.param." + name] = p.attribute("value");
    v.env_param_order.push_back(name);
  }
  for (const auto& k : kKeys) {
    // Validation has filled in the defaults, so every attribute is present.
    v.by_key[std::string(k.element) + "." + k.attribute] = root.child(k.element).attribute(k.attribute);
  }
  return v;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string to_xml(const Values& v) {
  std::ostringstream x;
  auto at = [&v](const std::string& key) { return escape(v.by_key.at(key)); };
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<experiment name=\"" << at("name") << "\" seed=\"" << at("seed") << "\">\n";
  x << "  <env name=\"" << at("env.name") << "\">\n";
  for (const auto& p : v.env_param_order) {
    x << "    <param name=\"" << escape(p) << "\" value=\"" << at("env.param." + p) << "\"/>\n";
  }
  x << "  </env>\n";
  for (const char* element : kElements) {
    x << "  <" << element;
    for (const auto& k : kKeys) {
      if (std::string_view(k.element) == element) x << ' ' << k.attribute << "=\"" << at(std::string(element) + "." + k.attribute) << '"';
    }
    x << "/>\n";
  }
  x << "</experiment>\n";
  return x.str();
}

void apply_overrides(Values& v, const std::vector<std::string>& overrides, const std::string& source) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw core::ConfigError(source, 0, "--set '" + o + "': expected key=value");
    }
    const std::string key = o.substr(0, eq);
    const std::string value = o.substr(eq + 1);
    if (key.rfind("env.param.", 0) == 0 && key.size() > 10) {
      if (!v.by_key.contains(key)) v.env_param_order.push_back(key.substr(10));
      v.by_key[key] = value;
      continue;
    }
    if (!v.by_key.contains(key)) {
      std::string known = "name, seed, env.name, env.param.NAME";
      for (const auto& k : kKeys) known += std::string(", ") + k.element + "." + k.attribute;
      throw core::ConfigError(source, 0, "--set '" + o + "': unknown key '" + key + "' (known: " + known + ")");
    }
    v.by_key[key] = value;
  }
}

Experiment build(const core::XmlElement& root, const std::string& source) {
  Experiment e;
  e.source = source;
  e.name = root.get<std::string>("name");
  e.seed = static_cast<std::uint64_t>(root.get<std::int64_t>("seed"));
  const auto env = root.child("env");
  e.env_name = env.get<std::string>("name");
  for (const auto& p : env.children("param")) e.env_params.emplace_back(p.attribute("name"), p.attribute("value"));

  const auto alg = root.child("algorithm");
  A3c3Config& c = e.a3c3;
  c.critic = alg.get<std::string>("name") == "a3c2" ? CriticKind::kLocal : CriticKind::kCentral;
  c.gamma = alg.get<double>("gamma");
  c.adam.learning_rate = alg.get<double>("learning_rate");
  c.comm_size = alg.get<int>("comm_size");
  c.n_step = alg.get<int>("n_step");
  c.entropy_coef = alg.get<double>("entropy_coef");
  c.entropy_coef_final = alg.get<double>("entropy_coef_final");
  c.entropy_anneal_steps = alg.get<std::int64_t>("entropy_anneal_steps");
  c.value_coef = alg.get<double>("value_coef");
  c.clip_norm = alg.get<double>("clip_norm");
  c.adam.beta1 = alg.get<double>("adam_beta1");
  c.adam.beta2 = alg.get<double>("adam_beta2");
  c.adam.epsilon = alg.get<double>("adam_epsilon");
  const int critic_inputs = alg.get<int>("critic_inputs");
  c.critic_actions = (critic_inputs & 1) != 0;
  c.critic_messages = (critic_inputs & 2) != 0;
  c.critic_observation = (critic_inputs & 4) != 0;
  if (critic_inputs != 0 && c.critic == CriticKind::kLocal) {
    alg.fail("critic_inputs extend the centralized critic; a3c2's local critic has none");
  }
  if (c.critic_messages && c.comm_size == 0) {
    alg.fail("critic_inputs " + std::to_string(critic_inputs) + " gives the critic the received messages, but comm_size is 0");
  }
  const auto net = root.child("network");
  c.comm_hidden = net.get<int>("comm_hidden");
  c.hidden1 = net.get<int>("hidden1");
  c.hidden2 = net.get<int>("hidden2");
  c.hidden_activation = *parse_activation(net.get<std::string>("activation"));  // the schema's enumeration
  const auto ch = root.child("channel");
  c.comm_noise = ch.get<double>("noise");
  c.delivery_failure = ch.get<double>("delivery_failure");
  c.jumble = ch.get<double>("jumble");
  const auto orig = root.child("original");
  c.original_credit_map = orig.get<bool>("credit_map");
  c.original_carry_training = orig.get<bool>("carry_training");
  c.original_timeout_terminal = orig.get<bool>("timeout_terminal");
  c.pooled_update = orig.get<bool>("pooled_update");
  const auto w = root.child("workers");
  e.workers = w.get<int>("count");
  const auto sharing = w.get<std::string>("sharing");  // the schema's enumeration
  e.sharing = sharing == "locked" ? SharingMode::kLocked : sharing == "striped" ? SharingMode::kStriped : SharingMode::kHogwild;
  const auto b = root.child("budget");
  e.budget_env_steps = b.get<std::int64_t>("env_steps");
  e.budget_episodes = b.get<std::int64_t>("episodes");
  if (e.budget_env_steps == 0 && e.budget_episodes == 0) {
    b.fail("the budget needs env_steps or episodes (or both) above 0, or training would never stop");
  }
  const auto out = root.child("output");
  e.output_dir = out.get<std::string>("dir");
  e.checkpoint_every = out.get<std::int64_t>("checkpoint_every");
  return e;
}

Experiment resolve(const core::XmlDocument& doc, const std::string& source, const std::vector<std::string>& overrides) {
  if (overrides.empty()) return build(doc.root(), source);
  Values v = read_values(doc.root());
  apply_overrides(v, overrides, source);
  std::string with = source + " with --set";
  for (const auto& o : overrides) with += " " + o;
  const auto patched = core::XmlDocument::parse(to_xml(v), with, experiment_schema());
  return build(patched.root(), source);
}

}  // namespace

const core::XmlSchema& experiment_schema() {
  static const core::XmlSchema schema = core::XmlSchema::from_text(experiment_xsd(), "experiment.xsd");
  return schema;
}

Experiment load_experiment(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const auto doc = core::XmlDocument::load(file, experiment_schema());
  return resolve(doc, file.string(), overrides);
}

Experiment parse_experiment(std::string_view text, const std::string& source_name,
                            const std::vector<std::string>& overrides) {
  const auto doc = core::XmlDocument::parse(text, source_name, experiment_schema());
  return resolve(doc, source_name, overrides);
}

int critic_inputs_code(const A3c3Config& c) {
  return (c.critic_actions ? 1 : 0) + (c.critic_messages ? 2 : 0) + (c.critic_observation ? 4 : 0);
}

std::string experiment_to_xml(const Experiment& e) {
  Values v;
  const A3c3Config& c = e.a3c3;
  auto num = [](double x) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s.precision(17);
    s << x;
    return s.str();
  };
  auto flag = [](bool b) { return std::string(b ? "true" : "false"); };
  v.by_key = {
      {"name", e.name},
      {"seed", std::to_string(e.seed)},
      {"env.name", e.env_name},
      {"algorithm.name", c.critic == CriticKind::kLocal ? "a3c2" : "a3c3"},
      {"algorithm.gamma", num(c.gamma)},
      {"algorithm.learning_rate", num(c.adam.learning_rate)},
      {"algorithm.comm_size", std::to_string(c.comm_size)},
      {"algorithm.n_step", std::to_string(c.n_step)},
      {"algorithm.entropy_coef", num(c.entropy_coef)},
      {"algorithm.entropy_coef_final", num(c.entropy_coef_final)},
      {"algorithm.entropy_anneal_steps", std::to_string(c.entropy_anneal_steps)},
      {"algorithm.value_coef", num(c.value_coef)},
      {"algorithm.clip_norm", num(c.clip_norm)},
      {"algorithm.adam_beta1", num(c.adam.beta1)},
      {"algorithm.adam_beta2", num(c.adam.beta2)},
      {"algorithm.adam_epsilon", num(c.adam.epsilon)},
      {"algorithm.critic_inputs", std::to_string(critic_inputs_code(c))},
      {"network.comm_hidden", std::to_string(c.comm_hidden)},
      {"network.hidden1", std::to_string(c.hidden1)},
      {"network.hidden2", std::to_string(c.hidden2)},
      {"network.activation", std::string(activation_name(c.hidden_activation))},
      {"channel.noise", num(c.comm_noise)},
      {"channel.delivery_failure", num(c.delivery_failure)},
      {"channel.jumble", num(c.jumble)},
      {"original.credit_map", flag(c.original_credit_map)},
      {"original.carry_training", flag(c.original_carry_training)},
      {"original.timeout_terminal", flag(c.original_timeout_terminal)},
      {"original.pooled_update", flag(c.pooled_update)},
      {"workers.count", std::to_string(e.workers)},
      {"workers.sharing", e.sharing == SharingMode::kLocked    ? "locked"
                          : e.sharing == SharingMode::kStriped ? "striped"
                                                               : "hogwild"},
      {"budget.env_steps", std::to_string(e.budget_env_steps)},
      {"budget.episodes", std::to_string(e.budget_episodes)},
      {"output.dir", e.output_dir.string()},
      {"output.checkpoint_every", std::to_string(e.checkpoint_every)},
  };
  for (const auto& [name, value] : e.env_params) {
    v.by_key["env.param." + name] = value;
    v.env_param_order.push_back(name);
  }
  return to_xml(v);
}

}  // namespace ssl::learning
