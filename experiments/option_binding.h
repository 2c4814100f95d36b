#pragma once
// How one registry row reads and writes its field of FitPipelineOptions.
// The helpers build a row from the field's struct path, so the key is the
// path by construction (see fit_option_table.cc).

#include <functional>
#include <string>
#include <vector>

#include "experiments/option_schema.h"
#include "pipeline/fit_pipeline_options.h"

namespace tpfit {

struct FitOptionBinding {
  OptionSpec spec;
  std::function<OptionValue(const FitPipelineOptions&)> get;
  std::function<void(const OptionValue&, FitPipelineOptions*)> set;  // value already checked
};

// A numeric range; the *_open flags exclude that end.
struct OptionRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;
};
inline OptionRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
inline OptionRange OpenLow(double lo, double hi) { return {lo, hi, true, false}; }   // (lo, hi]
inline OptionRange OpenHigh(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
inline OptionRange Open(double lo, double hi) { return {lo, hi, true, true}; }

namespace option_binding_internal {
inline OptionSpec Spec(std::string key, OptionType type, const OptionRange& r, std::string doc) {
  OptionSpec s;
  s.key = std::move(key);
  s.type = type;
  s.min_value = r.lo;
  s.max_value = r.hi;
  s.min_exclusive = r.lo_open;
  s.max_exclusive = r.hi_open;
  s.doc = std::move(doc);
  return s;
}
}  // namespace option_binding_internal

// `field` is a generic lambda returning a reference to the member, used on
// const and non-const options alike.
template <typename F>
FitOptionBinding Double(std::string key, F field, const OptionRange& range, const char* doc) {
  FitOptionBinding b;
  b.spec = option_binding_internal::Spec(std::move(key), OptionType::kDouble, range, doc);
  b.get = [field](const FitPipelineOptions& o) { return OptionValue(field(o)); };
  b.set = [field](const OptionValue& v, FitPipelineOptions* o) {
    field(*o) = std::holds_alternative<double>(v) ? std::get<double>(v)
                                                  : static_cast<double>(std::get<std::int64_t>(v));
  };
  return b;
}

template <typename F>
FitOptionBinding Int(std::string key, F field, const OptionRange& range, const char* doc) {
  FitOptionBinding b;
  b.spec = option_binding_internal::Spec(std::move(key), OptionType::kInt, range, doc);
  b.get = [field](const FitPipelineOptions& o) {
    return OptionValue(static_cast<std::int64_t>(field(o)));
  };
  b.set = [field](const OptionValue& v, FitPipelineOptions* o) {
    field(*o) = static_cast<int>(std::get<std::int64_t>(v));
  };
  return b;
}

template <typename F>
FitOptionBinding Bool(std::string key, F field, const char* doc) {
  FitOptionBinding b;
  b.spec = option_binding_internal::Spec(std::move(key), OptionType::kBool, {}, doc);
  b.get = [field](const FitPipelineOptions& o) { return OptionValue(field(o)); };
  b.set = [field](const OptionValue& v, FitPipelineOptions* o) { field(*o) = std::get<bool>(v); };
  return b;
}

// A string backed by an enum; the strings are the enum's name function.
template <typename E, typename F>
FitOptionBinding Choice(std::string key, F field, std::vector<E> values, const char* (*name)(E),
                        const char* doc) {
  FitOptionBinding b;
  b.spec = option_binding_internal::Spec(std::move(key), OptionType::kString, {}, doc);
  for (E e : values) b.spec.choices.push_back(name(e));
  b.get = [field, name](const FitPipelineOptions& o) {
    return OptionValue(std::string(name(field(o))));
  };
  b.set = [field, values, name](const OptionValue& v, FitPipelineOptions* o) {
    for (E e : values) {
      if (std::get<std::string>(v) == name(e)) field(*o) = e;
    }
  };
  return b;
}

}  // namespace tpfit

// The key and accessor of a field from its struct path: KEY_FIELD(blend.num_spans).
#define TPFIT_KEY_FIELD(path) \
#path, [](auto& o) -> auto& { return o.path; }
