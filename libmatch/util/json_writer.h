// A minimal JSON writer for summaries and logs (objects, arrays, numbers, strings, booleans).
// Numbers are written with round-trip precision; NaN/Inf become null (JSON has no such values).
#pragma once

#include <string>
#include <vector>

namespace libmatch {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(const std::string& key);
  JsonWriter& Value(double v);
  JsonWriter& Value(int v);
  JsonWriter& Value(long v);
  JsonWriter& Value(bool v);
  JsonWriter& Value(const std::string& v);
  JsonWriter& Value(const char* v) { return Value(std::string(v)); }
  // A value that is already JSON text (e.g. another writer's output), inserted as is.
  JsonWriter& Raw(const std::string& json);
  template <typename T>
  JsonWriter& Field(const std::string& key, const T& v) {
    return Key(key).Value(v);
  }
  const std::string& str() const { return out_; }

 private:
  void Separate();
  void WriteString(const std::string& v);
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written yet
  bool after_key_ = false;
};

}  // namespace libmatch
