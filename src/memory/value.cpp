#include "memory/value.h"

#include <cstdio>

namespace star::memory {

const char* type_name(ValueType t) {
  switch (t) {
    case ValueType::Bool: return "bool";
    case ValueType::Int: return "int";
    case ValueType::Number: return "number";
    case ValueType::String: return "string";
  }
  return "?";
}

std::string Value::to_string() const {
  switch (type) {
    case ValueType::Bool: return b ? "true" : "false";
    case ValueType::Int: return std::to_string(i);
    case ValueType::Number: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", num);
      return buf;
    }
    case ValueType::String: return str;
  }
  return "";
}

}  // namespace star::memory
