// A typed value: CP parameters, bound task settings and notepad variables.
#pragma once
#include <cstdint>
#include <string>

namespace star::memory {

enum class ValueType : uint8_t { Bool, Int, Number, String };

const char* type_name(ValueType t);

struct Value {
  ValueType type = ValueType::Number;
  bool b = false;
  int64_t i = 0;
  double num = 0.0;  // also holds Int as double, so number() works on both
  std::string str;

  static Value boolean(bool v) { Value x; x.type = ValueType::Bool; x.b = v; x.num = v; return x; }
  static Value integer(int64_t v) { Value x; x.type = ValueType::Int; x.i = v; x.num = static_cast<double>(v); return x; }
  static Value number(double v) { Value x; x.type = ValueType::Number; x.num = v; x.i = static_cast<int64_t>(v); return x; }
  static Value string(std::string v) { Value x; x.type = ValueType::String; x.str = std::move(v); return x; }
  std::string to_string() const;
};

}  // namespace star::memory
