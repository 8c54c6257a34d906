#pragma once
// Typed construction parameters of an environment. Each registered environment declares its
// parameters (name, type, default, range); callers pass values as EnvParams, from code or as
// text from an experiment file, and the registry checks them against the declaration before
// the factory sees a ResolvedParams in which every declared parameter has a checked value.
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace ssl::envs {

enum class ParamType { kBool, kInt, kReal };

// A value as a caller gives it; text is parsed according to the declared type.
using ParamValue = std::variant<bool, std::int64_t, double, std::string>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kInt;
  double default_value = 0.0;  // for kBool: 0 or 1
  double min = 0.0;            // inclusive range, for kInt and kReal
  double max = 0.0;
  std::string help;
};

class EnvParams {
 public:
  EnvParams() = default;
  EnvParams& set(const std::string& name, ParamValue value);
  // Overloads so that set("num_agents", 4), set("noise", 0.5), set("flag", true) and
  // set("num_agents", "4") each store the alternative they spell.
  EnvParams& set(const std::string& name, bool value) { return set(name, ParamValue{value}); }
  EnvParams& set(const std::string& name, int value) {
    return set(name, ParamValue{std::int64_t{value}});
  }
  EnvParams& set(const std::string& name, double value) { return set(name, ParamValue{value}); }
  EnvParams& set(const std::string& name, const char* text) {
    return set(name, ParamValue{std::string(text)});
  }

  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  std::map<std::string, ParamValue> values_;
};

class ResolvedParams {
 public:
  // Throws EnvError naming `env` when a value is undeclared, mistyped or out of range.
  ResolvedParams(const std::string& env, const std::vector<ParamSpec>& specs, const EnvParams& given);

  // Asking for a parameter the environment did not declare (or as another type) is a
  // programming error: std::logic_error.
  bool get_bool(const std::string& name) const;
  int get_int(const std::string& name) const;
  double get_real(const std::string& name) const;

 private:
  struct Entry {
    ParamType type;
    double value;
  };
  const Entry& find(const std::string& name, ParamType type) const;

  std::map<std::string, Entry> entries_;
};

}  // namespace ssl::envs
