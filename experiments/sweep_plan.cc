#include "experiments/sweep_plan.h"

#include <cstdio>

#include "base/json_writer.h"

namespace tpfit {

std::string Fnv1a64Hex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string EffectiveConfigJson(const ExperimentConfig& config, const DatasetSpec& dataset,
                                const OptionMap& options) {
  JsonWriter w;
  w.BeginObject();
  w.Field("stage", config.stage);
  w.Key("dataset").BeginObject();
  w.Field("name", dataset.name);
  if (!dataset.file.empty()) {
    w.Field("file", dataset.file);
    if (!dataset.params.empty()) {  // slicing; absent keeps older hashes
      w.Key("params").BeginObject();
      for (const auto& [k, v] : dataset.params) w.Field(k, v);
      w.EndObject();
    }
  } else {
    w.Field("generator", dataset.generator);
    w.Field("seed", static_cast<std::int64_t>(dataset.seed));
    w.Key("params").BeginObject();
    for (const auto& [k, v] : dataset.params) w.Field(k, v);
    w.EndObject();
  }
  w.EndObject();
  w.Key("options").BeginObject();
  for (const auto& [k, v] : options) {
    w.Key(k);
    std::visit([&w](const auto& x) { w.Value(x); }, v);
  }
  w.EndObject();
  w.EndObject();
  return w.str();
}

std::vector<SweepPoint> ExpandSweep(const ExperimentConfig& config) {
  // Combinations of axis values, as index tuples.
  std::vector<std::vector<std::size_t>> combos;
  const std::size_t num_axes = config.axes.size();
  if (num_axes == 0) {
    combos.push_back({});
  } else if (config.mode == SweepMode::kZip) {
    for (std::size_t i = 0; i < config.axes.front().values.size(); ++i) {
      combos.push_back(std::vector<std::size_t>(num_axes, i));
    }
  } else {
    std::vector<std::size_t> idx(num_axes, 0);
    for (;;) {
      combos.push_back(idx);
      // Odometer increment, last axis fastest.
      int a = static_cast<int>(num_axes) - 1;
      while (a >= 0 && ++idx[a] == config.axes[a].values.size()) {
        idx[a] = 0;
        --a;
      }
      if (a < 0) break;
    }
  }
  std::vector<SweepPoint> points;
  for (std::size_t d = 0; d < config.datasets.size(); ++d) {
    for (const std::vector<std::size_t>& combo : combos) {
      SweepPoint p;
      p.index = points.size();
      p.dataset_index = d;
      p.options = config.base_options;
      for (std::size_t a = 0; a < num_axes; ++a) {
        const OptionValue& v = config.axes[a].values[combo[a]];
        p.options[config.axes[a].key] = v;
        p.axis_values[config.axes[a].key] = v;
      }
      p.effective_config = EffectiveConfigJson(config, config.datasets[d], p.options);
      p.hash = Fnv1a64Hex(p.effective_config);
      points.push_back(std::move(p));
    }
  }
  return points;
}

Status ParseShard(const std::string& text, Shard* shard) {
  int k = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 1 || k > n) {
    return Status::InvalidInput("--shard must be K/N with 1 <= K <= N, got '" + text + "'");
  }
  shard->index = k;
  shard->count = n;
  return Status::Ok();
}

}  // namespace tpfit
