#include "experiments/experiment_config.h"

#include <glog/logging.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "base/atomic_file.h"

namespace tpfit {
namespace {

// Carries the file name so that every error names file:line:column.
class ConfigErrors {
 public:
  explicit ConfigErrors(std::string file) : file_(std::move(file)) {}
  Status At(const YAML::Node& node, const std::string& what) const {
    return Status::InvalidInputAt(Location(node), what);
  }
  SourceLocation Location(const YAML::Node& node) const {
    SourceLocation where{file_, 0, 0};
    if (node.IsDefined()) {
      where.line = node.Mark().line + 1;
      where.column = node.Mark().column + 1;
    }
    return where;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// A YAML scalar as a typed value: true/false, integers, floats, else string.
OptionValue ScalarValue(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() != "!") {  // unquoted: may be typed
    if (text == "true" || text == "false") return text == "true";
    std::int64_t i;
    if (YAML::convert<std::int64_t>::decode(node, i) &&
        text.find_first_of(".eE") == std::string::npos) {
      return i;
    }
    double d;
    if (YAML::convert<double>::decode(node, d)) return d;
  }
  return text;
}

Status CheckKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                 const std::string& where, const ConfigErrors& err) {
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (!Contains(allowed, key)) {
      std::string all;
      for (const std::string& a : allowed) all += (all.empty() ? "" : ", ") + a;
      return err.At(kv.first, "unknown key '" + key + "' in " + where + " (allowed: " + all + ")");
    }
  }
  return Status::Ok();
}

// The key an alias stands for, with a deprecation warning naming where.
std::string CanonicalKey(const OptionSchema& schema, const std::string& key, const YAML::Node& node,
                         const ConfigErrors& err) {
  if (!schema.IsAlias(key)) return key;
  LOG(WARNING) << err.Location(node).ToString() << ": option key '" << key
               << "' is deprecated; use '" << schema.Canonical(key) << "'";
  return schema.Canonical(key);
}

Status FlattenOptions(const YAML::Node& node, const std::string& prefix, const OptionSchema& schema,
                      const ConfigErrors& err, OptionMap* out,
                      std::map<std::string, SourceLocation>* locations) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      if (Status s = FlattenOptions(kv.second, key, schema, err, out, locations); !s.ok()) {
        return s;
      }
      continue;
    }
    if (!kv.second.IsScalar()) return err.At(kv.second, "'" + key + "' must be a single value");
    const OptionValue value = ScalarValue(kv.second);
    std::string why;
    if (!schema.Check(key, value, &why)) return err.At(kv.first, why);
    const std::string canonical = CanonicalKey(schema, key, kv.first, err);
    if (out->count(canonical) > 0) return err.At(kv.first, "'" + canonical + "' is set twice");
    (*out)[canonical] = value;
    (*locations)[canonical] = err.Location(kv.first);
  }
  return Status::Ok();
}

// A list of values, or a range {from, to, num, scale: linear|log} / {from, to, step}.
Status AxisValues(const YAML::Node& node, const std::string& key, const OptionSchema& schema,
                  const ConfigErrors& err, std::vector<OptionValue>* values) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) {
      if (!item.IsScalar()) return err.At(item, "sweep values of '" + key + "' must be scalars");
      values->push_back(ScalarValue(item));
    }
  } else if (node.IsMap()) {
    if (Status s = CheckKeys(node, {"from", "to", "num", "step", "scale"}, "range of '" + key + "'",
                             err);
        !s.ok()) {
      return s;
    }
    if (!node["from"] || !node["to"]) return err.At(node, "range of '" + key + "' needs from and to");
    double from = 0, to = 0;
    if (!YAML::convert<double>::decode(node["from"], from) ||
        !YAML::convert<double>::decode(node["to"], to)) {
      return err.At(node, "range of '" + key + "': from/to must be numbers");
    }
    const std::string scale = node["scale"] ? node["scale"].Scalar() : "linear";
    if (scale != "linear" && scale != "log") {
      return err.At(node["scale"], "scale must be linear or log");
    }
    int num = 0;
    if (node["num"]) {
      if (!YAML::convert<int>::decode(node["num"], num) || num < 1 || num > 10000) {
        return err.At(node["num"], "num must be an integer in [1, 10000]");
      }
    } else if (node["step"]) {
      double step = 0;
      if (!YAML::convert<double>::decode(node["step"], step) || !(step > 0) || scale == "log") {
        return err.At(node["step"], "step must be a positive number (linear scale only)");
      }
      num = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
      if (num < 1 || num > 10000) return err.At(node, "range gives " + std::to_string(num) + " values");
    } else {
      return err.At(node, "range of '" + key + "' needs num or step");
    }
    if (scale == "log" && !(from > 0 && to > 0)) {
      return err.At(node, "log range of '" + key + "' needs positive from and to");
    }
    for (int i = 0; i < num; ++i) {
      const double f = num == 1 ? 0.0 : static_cast<double>(i) / (num - 1);
      const double v = scale == "log" ? from * std::pow(to / from, f) : from + f * (to - from);
      values->push_back(v);
    }
  } else {
    return err.At(node, "sweep axis '" + key + "' must be a list or a range");
  }
  if (values->empty()) return err.At(node, "sweep axis '" + key + "' has no values");
  const OptionSpec* spec = schema.Find(key);
  for (OptionValue& v : *values) {
    // An integer written for a double option is the double.
    if (spec != nullptr && spec->type == OptionType::kDouble &&
        std::holds_alternative<std::int64_t>(v)) {
      v = static_cast<double>(std::get<std::int64_t>(v));
    }
    // A range over an integer option yields whole doubles: they are the ints.
    if (spec != nullptr && spec->type == OptionType::kInt && std::holds_alternative<double>(v) &&
        std::get<double>(v) == std::round(std::get<double>(v)) &&
        std::abs(std::get<double>(v)) < 9e15) {
      v = static_cast<std::int64_t>(std::llround(std::get<double>(v)));
    }
    std::string why;
    if (!schema.Check(key, v, &why)) return err.At(node, why);
  }
  return Status::Ok();
}

// The params map of a dataset: every key in `allowed`, every value finite.
Status ParseParams(const YAML::Node& node, const std::vector<std::string>& allowed,
                   const std::string& owner, const ConfigErrors& err, DatasetSpec* d) {
  if (!node) return Status::Ok();
  if (!node.IsMap()) return err.At(node, "params must be a map");
  for (const auto& kv : node) {
    const std::string k = kv.first.Scalar();
    if (!Contains(allowed, k)) return err.At(kv.first, "unknown parameter '" + k + "' of " + owner);
    double v;
    if (!YAML::convert<double>::decode(kv.second, v) || !std::isfinite(v)) {
      return err.At(kv.second, "parameter '" + k + "' must be a finite number");
    }
    d->params[k] = v;
  }
  return Status::Ok();
}

Status ParseDataset(const YAML::Node& node, const ConfigVocabulary& vocab,
                    const std::filesystem::path& base_dir, const ConfigErrors& err,
                    DatasetSpec* d) {
  if (!node.IsMap()) return err.At(node, "each dataset must be a map with file or generator");
  if (Status s = CheckKeys(node, {"name", "file", "generator", "seed", "params"}, "dataset", err);
      !s.ok()) {
    return s;
  }
  if (node["file"].IsDefined() == node["generator"].IsDefined()) {
    return err.At(node, "a dataset needs exactly one of file and generator");
  }
  if (node["file"]) {
    std::filesystem::path p = node["file"].Scalar();
    if (p.is_relative()) p = base_dir / p;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) {
      return err.At(node["file"], "dataset file '" + node["file"].Scalar() + "' not found (as " +
                                      p.lexically_normal().string() + ")");
    }
    d->file = p.lexically_normal().string();
    d->name = p.stem().string();
    if (Status s = ParseParams(node["params"], vocab.file_params, "a file dataset", err, d);
        !s.ok()) {
      return s;
    }
  } else {
    d->generator = node["generator"].Scalar();
    const auto g = std::find_if(vocab.generators.begin(), vocab.generators.end(),
                                [&](const GeneratorSpec& s) { return s.name == d->generator; });
    if (g == vocab.generators.end()) {
      return err.At(node["generator"], "unknown generator '" + d->generator + "'");
    }
    if (Status s = ParseParams(node["params"], g->params, "generator " + g->name, err, d);
        !s.ok()) {
      return s;
    }
    d->name = d->generator;
  }
  if (node["seed"]) {
    if (!YAML::convert<std::uint64_t>::decode(node["seed"], d->seed)) {
      return err.At(node["seed"], "seed must be a non-negative integer");
    }
  }
  if (node["name"]) d->name = node["name"].Scalar();
  return Status::Ok();
}

}  // namespace

Status ParseExperimentConfig(const std::string& yaml_text, const std::string& source_path,
                             const ConfigVocabulary& vocab, ExperimentConfig* config) {
  const ConfigErrors err(source_path);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    return Status::InvalidInputAt({source_path, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root.IsMap()) return err.At(root, "an experiment config must be a YAML map");
  if (Status s = CheckKeys(root, {"name", "description", "stage", "datasets", "options", "sweep",
                                  "figures"},
                           "the config", err);
      !s.ok()) {
    return s;
  }
  *config = ExperimentConfig();
  config->source_path = source_path;
  if (!root["name"] || !root["name"].IsScalar()) return err.At(root, "missing key 'name'");
  config->name = root["name"].Scalar();
  for (char c : config->name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') {
      return err.At(root["name"], "name may contain only letters, digits, '_' and '-'");
    }
  }
  if (root["description"]) config->description = root["description"].Scalar();
  if (root["stage"]) {
    config->stage = root["stage"].Scalar();
    if (!Contains(vocab.stages, config->stage)) {
      return err.At(root["stage"], "unknown stage '" + config->stage + "'");
    }
  }
  const std::filesystem::path base_dir = std::filesystem::path(source_path).parent_path();
  const YAML::Node datasets = root["datasets"];
  if (!datasets || !datasets.IsSequence() || datasets.size() == 0) {
    return err.At(datasets ? datasets : root, "'datasets' must be a non-empty list");
  }
  for (const YAML::Node& d : datasets) {
    DatasetSpec spec;
    if (Status s = ParseDataset(d, vocab, base_dir, err, &spec); !s.ok()) return s;
    config->datasets.push_back(spec);
  }
  if (root["options"]) {
    if (!root["options"].IsMap()) return err.At(root["options"], "'options' must be a map");
    if (Status s = FlattenOptions(root["options"], "", *vocab.options, err, &config->base_options,
                                  &config->option_locations);
        !s.ok()) {
      return s;
    }
  }
  if (const YAML::Node sweep = root["sweep"]) {
    if (!sweep.IsMap()) return err.At(sweep, "'sweep' must be a map");
    if (Status s = CheckKeys(sweep, {"mode", "axes"}, "sweep", err); !s.ok()) return s;
    if (sweep["mode"]) {
      const std::string mode = sweep["mode"].Scalar();
      if (mode != "product" && mode != "zip") return err.At(sweep["mode"], "mode must be product or zip");
      config->mode = mode == "zip" ? SweepMode::kZip : SweepMode::kProduct;
    }
    if (const YAML::Node axes = sweep["axes"]) {
      if (!axes.IsMap()) return err.At(axes, "'sweep.axes' must be a map of key: values");
      for (const auto& kv : axes) {
        SweepAxis axis;
        axis.key = kv.first.Scalar();
        if (vocab.options->Find(axis.key) == nullptr) {
          return err.At(kv.first, "unknown key '" + axis.key + "' in sweep.axes");
        }
        axis.key = CanonicalKey(*vocab.options, axis.key, kv.first, err);
        for (const SweepAxis& a : config->axes) {
          if (a.key == axis.key) return err.At(kv.first, "'" + axis.key + "' is swept twice");
        }
        axis.location = err.Location(kv.first);
        if (Status s = AxisValues(kv.second, axis.key, *vocab.options, err, &axis.values); !s.ok()) {
          return s;
        }
        config->axes.push_back(axis);
      }
    }
    if (config->mode == SweepMode::kZip) {
      for (const SweepAxis& a : config->axes) {
        if (a.values.size() != config->axes.front().values.size()) {
          return err.At(sweep["axes"], "zip mode needs axes of equal length ('" + a.key + "' has " +
                                           std::to_string(a.values.size()) + ")");
        }
      }
    }
  }
  if (const YAML::Node figures = root["figures"]) {
    if (!figures.IsSequence()) return err.At(figures, "'figures' must be a list");
    for (const YAML::Node& f : figures) {
      if (!Contains(vocab.figures, f.Scalar())) return err.At(f, "unknown figure '" + f.Scalar() + "'");
      config->figures.push_back(f.Scalar());
    }
  }
  return Status::Ok();
}

Status LoadExperimentConfig(const std::string& path, const ConfigVocabulary& vocab,
                            ExperimentConfig* config) {
  std::string text;
  if (Status s = ReadFile(path, &text); !s.ok()) return s;
  return ParseExperimentConfig(text, path, vocab, config);
}

}  // namespace tpfit
