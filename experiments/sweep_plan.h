#pragma once
// Expands an experiment into its points: every data set times every sweep
// combination (cartesian product, or the i-th value of every axis in zip
// mode). Each point carries its full effective options and a hash of them, so
// results are keyed by what was run, not by when.

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/experiment_config.h"

namespace tpfit {

struct SweepPoint {
  std::size_t index = 0;          // position in the plan (stable for a config)
  std::size_t dataset_index = 0;  // into ExperimentConfig::datasets
  OptionMap options;              // base options overridden by the axis values
  OptionMap axis_values;          // just the swept keys
  std::string effective_config;   // canonical JSON of what is run
  std::string hash;               // 16 hex digits of FNV-1a 64 of effective_config
  // Every option of the registry as this point runs it (JSON object), filled
  // by ResolveSweepPoints; recorded beside effective_config, not hashed.
  std::string full_options_json;
};

std::vector<SweepPoint> ExpandSweep(const ExperimentConfig& config);

// Canonical JSON: stage, the data set (file or generator, params, seed) and
// the sorted options. The software version is recorded beside the results but
// not hashed, so a rebuilt binary resumes an interrupted sweep.
std::string EffectiveConfigJson(const ExperimentConfig& config, const DatasetSpec& dataset,
                                const OptionMap& options);

std::string Fnv1a64Hex(const std::string& text);

// --shard K/N: point i belongs to shard K when i % N == K - 1.
struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  bool Contains(std::size_t point_index) const {
    return static_cast<int>(point_index % static_cast<std::size_t>(count)) == index - 1;
  }
};
[[nodiscard]] Status ParseShard(const std::string& text, Shard* shard);

}  // namespace tpfit
