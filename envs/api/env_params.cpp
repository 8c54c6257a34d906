#include "envs/api/env_params.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/text/parse_number.hpp"
#include "envs/api/env_error.hpp"

namespace ssl::envs {
namespace {

const char* type_name(ParamType type) {
  switch (type) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kReal:
      return "real";
  }
  return "?";
}

std::string describe(const ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return std::to_string(d); }
    std::string operator()(const std::string& s) const { return "'" + s + "'"; }
  };
  return std::visit(Visitor{}, value);
}

// The value as the declared type, or nothing when it cannot be read as one. Integers widen
// to reals; nothing narrows.
std::optional<double> convert(const ParamValue& value, ParamType type) {
  if (const auto* text = std::get_if<std::string>(&value)) {
    switch (type) {
      case ParamType::kBool: {
        const auto b = core::parse_bool(core::trim(*text));
        return b ? std::optional<double>(*b ? 1.0 : 0.0) : std::nullopt;
      }
      case ParamType::kInt: {
        const auto i = core::parse_int64(core::trim(*text));
        return i ? std::optional<double>(static_cast<double>(*i)) : std::nullopt;
      }
      case ParamType::kReal:
        return core::parse_double(core::trim(*text));
    }
    return std::nullopt;
  }
  switch (type) {
    case ParamType::kBool:
      if (const auto* b = std::get_if<bool>(&value)) return *b ? 1.0 : 0.0;
      return std::nullopt;
    case ParamType::kInt:
      if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
      return std::nullopt;
    case ParamType::kReal:
      if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
      if (const auto* d = std::get_if<double>(&value)) {
        return std::isfinite(*d) ? std::optional<double>(*d) : std::nullopt;
      }
      return std::nullopt;
  }
  return std::nullopt;
}

std::string declared_list(const std::vector<ParamSpec>& specs) {
  std::string list;
  for (const auto& spec : specs) list += (list.empty() ? "" : ", ") + spec.name;
  return list.empty() ? "none" : list;
}

}  // namespace

EnvParams& EnvParams::set(const std::string& name, ParamValue value) {
  values_[name] = std::move(value);
  return *this;
}

ResolvedParams::ResolvedParams(const std::string& env, const std::vector<ParamSpec>& specs,
                               const EnvParams& given) {
  for (const auto& spec : specs) entries_[spec.name] = Entry{spec.type, spec.default_value};
  for (const auto& [name, value] : given.values()) {
    const ParamSpec* spec = nullptr;
    for (const auto& candidate : specs) {
      if (candidate.name == name) spec = &candidate;
    }
    if (spec == nullptr) {
      throw EnvError("environment '" + env + "' has no parameter '" + name +
                     "' (it takes: " + declared_list(specs) + ")");
    }
    const auto converted = convert(value, spec->type);
    if (!converted) {
      throw EnvError("environment '" + env + "': parameter '" + name + "' must be a " +
                     type_name(spec->type) + ", got " + describe(value));
    }
    if (spec->type != ParamType::kBool && (*converted < spec->min || *converted > spec->max)) {
      throw EnvError("environment '" + env + "': parameter '" + name + "' = " + describe(value) +
                     " is outside [" + std::to_string(spec->min) + ", " +
                     std::to_string(spec->max) + "]");
    }
    entries_[name].value = *converted;
  }
}

const ResolvedParams::Entry& ResolvedParams::find(const std::string& name, ParamType type) const {
  const auto it = entries_.find(name);
  if (it == entries_.end() || it->second.type != type) {
    throw std::logic_error("ResolvedParams: no " + std::string(type_name(type)) + " parameter '" +
                           name + "' was declared");
  }
  return it->second;
}

bool ResolvedParams::get_bool(const std::string& name) const {
  return find(name, ParamType::kBool).value != 0.0;
}

int ResolvedParams::get_int(const std::string& name) const {
  return static_cast<int>(find(name, ParamType::kInt).value);
}

double ResolvedParams::get_real(const std::string& name) const {
  return find(name, ParamType::kReal).value;
}

}  // namespace ssl::envs
