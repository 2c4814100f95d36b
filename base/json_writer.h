#pragma once
// A small streaming JSON writer for result files (summaries, sweep points).
// Numbers are printed with 17 significant digits (round-trip exact) and
// non-finite doubles become null, so every file parses.

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace tpfit {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  // Object member name; the next value call supplies its value.
  JsonWriter& Key(const std::string& key);
  JsonWriter& Value(const std::string& v);
  JsonWriter& Value(const char* v) { return Value(std::string(v)); }
  JsonWriter& Value(double v);
  JsonWriter& Value(std::int64_t v);
  JsonWriter& Value(int v) { return Value(static_cast<std::int64_t>(v)); }
  JsonWriter& Value(std::size_t v) { return Value(static_cast<std::int64_t>(v)); }
  JsonWriter& Value(bool v);
  JsonWriter& Null();
  // Writes pre-serialised JSON as a value (e.g. a nested document).
  JsonWriter& Raw(const std::string& json);

  template <typename T>
  JsonWriter& Field(const std::string& key, const T& v) {
    Key(key);
    return Value(v);
  }
  JsonWriter& NumberArray(const std::vector<double>& values);

  // The document so far; complete once every Begin has its End.
  std::string str() const { return out_.str(); }

  static std::string Escape(const std::string& s);

 private:
  void BeforeValue();
  std::ostringstream out_;
  // One entry per open container: true once it holds an element.
  std::vector<bool> has_element_;
  bool after_key_ = false;
};

}  // namespace tpfit
