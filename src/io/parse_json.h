// Parsing a whole JSON file for the readers of hierarchies and specs, and
// what those readers share (private to the library: nlohmann-json is not
// part of its interface).
#ifndef POLYBLEND_SRC_IO_PARSE_JSON_H
#define POLYBLEND_SRC_IO_PARSE_JSON_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/limits.h>
#include "io/read_text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <istream>
#include <string>
#include <vector>

namespace polyblend::internal {

/// Refuses JSON text nested deeper than max_json_depth or with an object of
/// more than max_json_object_members members, before it is parsed: the
/// parser's tree copies itself recursively (deep nesting would overflow the
/// stack) and its ordered objects find keys by a linear search. A scan of
/// the text rather than nlohmann-json's parser callback, which sees the
/// depth but not the line that these refusals name.
inline void check_json_size(const std::string& text, const std::string& name) {
  std::vector<std::size_t> members;  // per open array or object; npos for an array
  constexpr std::size_t array = static_cast<std::size_t>(-1);
  std::size_t line = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '\\') ++i;
      in_string = c != '"';
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      members.push_back(c == '[' ? array : 0);
      if (members.size() > max_json_depth)
        throw File_error(name + ":" + std::to_string(line) + ": nested more than " + std::to_string(max_json_depth) +
                         " levels deep");
    } else if ((c == ']' || c == '}') && !members.empty()) {
      members.pop_back();
    } else if (c == ':' && !members.empty() && members.back() != array && ++members.back() > max_json_object_members) {
      throw File_error(name + ":" + std::to_string(line) + ": an object with more than " +
                       std::to_string(max_json_object_members) + " members");
    }
  }
}

/// The JSON tree of all of `in`, within the caps on text input (limits.h).
/// Throws File_error starting with `name` for text beyond them, text that is
/// not JSON and a number beyond the range of doubles (which the JSON grammar
/// allows).
/// With `callback`, nlohmann-json's parser callback, which sees every value
/// as it is parsed and can drop it from the tree.
inline nlohmann::ordered_json parse_json(std::istream& in, const std::string& source, const std::string& name,
                                         const nlohmann::ordered_json::parser_callback_t& callback = nullptr) {
  const std::string text = read_text(in, source);
  check_json_size(text, name);
  try {
    return nlohmann::ordered_json::parse(text, callback);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    throw File_error(name + ": not valid JSON (" + e.what() + ")");
  } catch (const nlohmann::ordered_json::out_of_range& e) {
    throw File_error(name + ": a number is beyond the range of doubles (" + e.what() + ")");
  }
}

/// `path.name`, or `path["name"]` when the name is not a plain identifier
/// (a spec's group names are free text).
inline std::string json_member(const std::string& path, const std::string& name) {
  const bool plain = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                     std::all_of(name.begin(), name.end(),
                                 [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
  if (!plain) return path + "[" + nlohmann::json(name).dump() + "]";
  return path.empty() ? name : path + "." + name;
}

/// `path[i]`.
inline std::string json_element(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

/// What the readers of hierarchy JSON and of blend specs share: refusals
/// that name the source and the field's path, and the fields of objects.
class Json_reader {
 public:
  using Json = nlohmann::ordered_json;

  /// `source` names the text in refusals; `fallback` when it is empty.
  Json_reader(std::string source, const char* fallback) : source_(source.empty() ? fallback : std::move(source)) {}

  /// Throws File_error "source: path: what".
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw File_error(source_ + ": " + (path.empty() ? "" : path + ": ") + what);
  }

  /// The field `name` of an object, or null.
  const Json* optional(const Json& object, const char* name) const {
    const auto it = object.find(name);
    return it == object.end() ? nullptr : &*it;
  }

  /// The field `name` of the object at `path`; refused when `object` is no
  /// object or has no such field.
  const Json& required(const Json& object, const std::string& path, const char* name) const {
    if (!object.is_object()) fail(path, "expected an object");
    if (const Json* v = optional(object, name)) return *v;
    fail(json_member(path, name), "missing field");
  }

 private:
  std::string source_;
};

}  // namespace polyblend::internal

#endif
