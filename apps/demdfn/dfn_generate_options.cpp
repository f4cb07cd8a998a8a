#include "dfn_generate_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <regex>
#include <string_view>
#include <utility>

#include "config/config_error.hpp"
#include "config/dfn_sections.hpp"
#include "config/dfn_spec_file.hpp"
#include "core/error.hpp"

namespace demdfn::cli {
namespace {

// Where each option goes in the entry (a key, or a key of its length or orientation table)
// when the entry does not hold it: the options of keys the reader names as missing or as
// rules' terms. --length and --dip read as the key their kind reads them as.
constexpr std::array<std::pair<std::string_view, std::string_view>, 31> kOptionOfKey = {{
    {"kind", "--kind"},
    {"set", "--set"},
    {"seed", "--seed"},
    {"length", "--length"},
    {"dip", "--dip"},
    {"centre", "--centre"},
    {"arrangement", "--arrangement"},
    {"gap", "--gap"},
    {"spacing", "--spacing"},
    {"offset", "--offset"},
    {"normal_separation", "--normal-separation"},
    {"along_separation", "--along-separation"},
    {"count", "--count"},
    {"intensity", "--intensity"},
    {"p20", "--p20"},
    {"p21", "--p21"},
    {"truncate", "--no-truncate"},
    {"margin", "--margin"},
    {"length.distribution", "--length-dist"},
    {"length.value", "--length"},
    {"length.min", "--length-min"},
    {"length.max", "--length-max"},
    {"length.mean", "--length-mean"},
    {"length.sd", "--length-sd"},
    {"length.exponent", "--length-exponent"},
    {"orientation.distribution", "--orientation"},
    {"orientation.dip", "--dip"},
    {"orientation.mean", "--dip"},
    {"orientation.min", "--dip-min"},
    {"orientation.max", "--dip-max"},
    {"orientation.kappa", "--kappa"},
}};

// The entry's table as the options make it, and which option gave each key.
class EntryTable {
 public:
  void put(std::string_view option, const std::string& path, ConfigValue value) {
    const std::size_t dot = path.find('.');
    if (dot == std::string::npos) {
      entry_.set(path, std::move(value));
    } else {
      entry_.table_at(path.substr(0, dot)).set(path.substr(dot + 1), std::move(value));
    }
    given_.emplace_back(path, std::string(option));
  }
  void put(std::string_view option, const std::string& path, const std::optional<double>& v) {
    if (v) put(option, path, ConfigValue::of(*v));
  }

  const ConfigValue& entry() const { return entry_; }

  // The option of a key path of the entry ("gap", "length.min"), if it has one.
  std::optional<std::string> option_of(std::string_view path) const {
    for (const auto& [key, option] : given_)
      if (key == path) return option;
    for (const auto& [key, option] : kOptionOfKey)
      if (key == path) return std::string(option);
    return std::nullopt;
  }

  // A nested table (length, orientation) as the options that made it: "--length-dist
  // uniform", or the options given in it ("--length-min and --length-max").
  std::optional<std::string> table_options(std::string_view table) const {
    const ConfigValue* t = entry_.find(table);
    if (t == nullptr || !t->is_table()) return std::nullopt;
    if (const ConfigValue* d = t->find("distribution"))
      return fmt::format("{} {}", *option_of(fmt::format("{}.distribution", table)), d->string);
    std::string options;
    for (const auto& [key, option] : given_)
      if (key.starts_with(fmt::format("{}.", table)))
        options += fmt::format("{}{}", options.empty() ? "" : " and ", option);
    return options;
  }

 private:
  ConfigValue entry_ = ConfigValue::table();
  std::vector<std::pair<std::string, std::string>> given_;
};

EntryTable entry_table(const EntryOptions& a) {
  EntryTable t;
  t.put("--kind", "kind", ConfigValue::of(a.kind));
  if (a.set) t.put("--set", "set", ConfigValue::of(static_cast<std::int64_t>(*a.set)));
  if (a.seed) t.put("--seed", "seed", ConfigValue::of(static_cast<std::int64_t>(*a.seed)));
  if (!a.centre.empty())
    t.put("--centre", "centre",
          ConfigValue::array({ConfigValue::of(a.centre[0]), ConfigValue::of(a.centre[1])}));
  if (!a.arrangement.empty()) t.put("--arrangement", "arrangement", ConfigValue::of(a.arrangement));
  t.put("--gap", "gap", a.gap);
  t.put("--spacing", "spacing", a.spacing);
  t.put("--offset", "offset", a.offset);
  t.put("--normal-separation", "normal_separation", a.normal_separation);
  t.put("--along-separation", "along_separation", a.along_separation);
  if (a.count) t.put("--count", "count", ConfigValue::of(static_cast<std::int64_t>(*a.count)));
  t.put("--intensity", "intensity", a.intensity);
  t.put("--p20", "p20", a.p20);
  t.put("--p21", "p21", a.p21);
  if (a.no_truncate) t.put("--no-truncate", "truncate", ConfigValue::of(false));
  t.put("--margin", "margin", a.margin);
  // The length: a number, or a table {distribution, value, min, ...} when a distribution or
  // one of its parameters is given.
  const bool length_table = a.length_dist || a.length_min || a.length_max || a.length_mean ||
                            a.length_sd || a.length_exponent;
  if (length_table) {
    if (a.length_dist)
      t.put("--length-dist", "length.distribution", ConfigValue::of(*a.length_dist));
    t.put("--length", "length.value", a.length);
    t.put("--length-min", "length.min", a.length_min);
    t.put("--length-max", "length.max", a.length_max);
    t.put("--length-mean", "length.mean", a.length_mean);
    t.put("--length-sd", "length.sd", a.length_sd);
    t.put("--length-exponent", "length.exponent", a.length_exponent);
  } else {
    t.put("--length", "length", a.length);
  }
  // The dip of a single or double crack; in a Baecher entry, the dip of a constant
  // orientation or the mean of a von Mises one, in its orientation table.
  const bool baecher = a.kind == to_string(DfnSpec::Kind::baecher);
  if (a.orientation)
    t.put("--orientation", "orientation.distribution", ConfigValue::of(*a.orientation));
  if (baecher) {
    const bool von_mises =
        a.orientation && *a.orientation == to_string(OrientationDistribution::Kind::von_mises);
    t.put("--dip", von_mises ? "orientation.mean" : "orientation.dip", a.dip);
  } else {
    t.put("--dip", "dip", a.dip);
  }
  t.put("--dip-min", "orientation.min", a.dip_min);
  t.put("--dip-max", "orientation.max", a.dip_max);
  t.put("--kappa", "orientation.kappa", a.kappa);
  return t;
}

// Replaces each match of `pattern` in `text` by what `with` makes of it.
template <class F>
std::string replace_each(const std::string& text, const std::regex& pattern, F with) {
  std::string out;
  auto last = text.cbegin();
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it) {
    out.append(last, (*it)[0].first);
    out += with(*it);
    last = (*it)[0].second;
  }
  out.append(last, text.cend());
  return out;
}

// A rule of the reader in the command line's words, the keys it names resolved in the table
// of the key it is about (`path`: "gap", "length.min", "" for the entry), then its parents:
//   kind = "baecher"               -> --kind baecher
//   distribution = "uniform", "exponential" or "lognormal" -> --length-dist uniform, ...
//   max = 0.01 must be >= min = 0.02 -> --length-max 0.01 must be >= --length-min 0.02
//   one of count, intensity, p20, p21 -> one of --count, --intensity, --p20, --p21
std::string in_option_words(const std::string& rule, const std::string& path, const EntryTable& t) {
  auto option = [&](const std::string& word) -> std::optional<std::string> {
    std::string scope = path;
    while (true) {
      if (auto o = t.option_of(scope.empty() ? word : fmt::format("{}.{}", scope, word))) return o;
      if (scope.empty()) return std::nullopt;
      const std::size_t dot = scope.rfind('.');
      scope = dot == std::string::npos ? std::string() : scope.substr(0, dot);
    }
  };
  static const std::regex assignment(
      R"re(\b([a-z][a-z0-9_]*) = ("[^"]*"(?:(?:, |,? or )"[^"]*")*)?)re");
  std::string out = replace_each(rule, assignment, [&](const std::smatch& m) {
    const auto o = option(m[1].str());
    if (!o) return m[0].str();
    std::string values = m[2].str();
    values.erase(std::remove(values.begin(), values.end(), '"'), values.end());
    return fmt::format("{} {}", *o, values);
  });
  static const std::regex list(
      R"re(\b(one of|either) ([a-z][a-z0-9_]*(?:(?:, |,? or )[a-z][a-z0-9_]*)+))re");
  static const std::regex word(R"re([a-z][a-z0-9_]*)re");
  return replace_each(out, list, [&](const std::smatch& m) {
    return fmt::format("{} {}", m[1].str(),
                       replace_each(m[2].str(), word, [&](const std::smatch& w) {
                         return option(w[0].str()).value_or(w[0].str());
                       }));
  });
}

// The error of the reader, `path` the key it is about inside the entry ("" for the entry).
Error option_error(const ConfigError& e, const EntryTable& t, const std::string& kind) {
  std::string path = e.key();
  const std::string entry = "dfn[0]";
  if (path.starts_with(entry)) path = path.substr(std::min(path.size(), entry.size() + 1));
  // What a key stands for: a table by the options that made it, a key by its option; the
  // entry by its kind.
  auto subject = [&](const std::string& key) {
    if (key.empty()) return fmt::format("--kind {}", kind);
    if (auto options = t.table_options(key)) return *options;
    return t.option_of(key).value_or(key);
  };
  // A missing key: what it holds is told as the descriptor tells it.
  const std::string missing = "missing required key (";
  if (const std::string& rule = e.rule(); rule.starts_with(missing) && rule.ends_with(")")) {
    const std::size_t dot = path.rfind('.');
    const std::string parent = dot == std::string::npos ? std::string() : path.substr(0, dot);
    return Error(fmt::format("{} needs {}: {}", subject(parent), subject(path),
                             rule.substr(missing.size(), rule.size() - missing.size() - 1)));
  }
  return Error(fmt::format("{}: {}", subject(path), in_option_words(e.rule(), path, t)));
}

}  // namespace

DfnSpec spec_from_options(const EntryOptions& options) {
  using Kind = DfnSpec::Kind;
  for (Kind k : {Kind::file, Kind::list, Kind::image})
    if (options.kind == to_string(k))
      throw Error(
          fmt::format("--kind {}: such entries are given in a spec file (demdfn dfn generate "
                      "SPEC.toml); the options describe single, double and baecher entries",
                      options.kind));
  const EntryTable t = entry_table(options);
  ConfigValue document = ConfigValue::table();
  document.set("dfn", ConfigValue::array({t.entry()}));
  try {
    DfnSpecFile file = dfn_spec_document(document, "command line");
    return std::move(file.entries.at(0));
  } catch (const ConfigError& e) {
    throw option_error(e, t, options.kind);
  }
}

std::optional<Domain> domain_from_options(const std::vector<double>& rectangle,
                                          const std::vector<double>& circle,
                                          const std::string& rectangle_option,
                                          const std::string& circle_option) {
  if (rectangle.empty() && circle.empty()) return std::nullopt;
  auto numbers = [](const std::vector<double>& values) {
    std::vector<ConfigValue> items;
    for (double v : values) items.push_back(ConfigValue::of(v));
    return ConfigValue::array(std::move(items));
  };
  ConfigValue table = ConfigValue::table();
  if (!rectangle.empty()) table.set("rectangle", numbers(rectangle));
  if (!circle.empty()) table.set("circle", numbers(circle));
  try {
    return dfn_spec_domain(table, "command line");
  } catch (const ConfigError& e) {
    // The keys and their shapes in the options' words:
    //   rectangle = [x0, y0, x1, y1] -> --domain x0 y0 x1 y1
    std::string rule = e.rule();
    const std::pair<std::string, std::string> words[] = {
        {"rectangle = [x0, y0, x1, y1]", rectangle_option + " x0 y0 x1 y1"},
        {"circle = [cx, cy, r]", circle_option + " cx cy r"}};
    for (const auto& [key, option] : words)
      if (const std::size_t at = rule.find(key); at != std::string::npos)
        rule.replace(at, key.size(), option);
    if (e.key() == "domain.rectangle") throw Error(fmt::format("{}: {}", rectangle_option, rule));
    if (e.key() == "domain.circle") throw Error(fmt::format("{}: {}", circle_option, rule));
    throw Error(rule);
  }
}

std::string entry_key_default(const std::string& key) {
  for (const auto& k : dfn_entry_section().keys)
    if (k.name == key) return k.absent;
  throw Error(fmt::format("no [[dfn]] key '{}'", key));
}

}  // namespace demdfn::cli
