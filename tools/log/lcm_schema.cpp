#include "tools/log/lcm_schema.hpp"

#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <sstream>

namespace forehand::logtools {

namespace {

const std::set<std::string>& primitives() {
  static const std::set<std::string> p{"boolean", "byte", "int8_t", "int16_t", "int32_t", "int64_t", "float", "double", "string"};
  return p;
}
bool is_primitive(const std::string& t) { return primitives().count(t) > 0; }

// Tokens of an .lcm text with their line numbers; /* */ comments dropped, each line's // comment
// kept aside in `comments` (a member's comment says its unit).
struct Token {
  std::string text;
  int line = 0;
};

std::vector<Token> tokenize(const std::string& s, const std::string& name, std::map<int, std::string>& comments) {
  std::vector<Token> out;
  int line = 1;
  for (size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (s.compare(i, 2, "//") == 0) {
      const size_t from = i + 2;
      while (i < s.size() && s[i] != '\n') ++i;
      const size_t first = s.find_first_not_of(" \t", from);
      if (first != std::string::npos && first < i) comments[line] = s.substr(first, i - first);
    } else if (s.compare(i, 2, "/*") == 0) {
      const size_t end = s.find("*/", i + 2);
      if (end == std::string::npos) throw SchemaError(name + ":" + std::to_string(line) + ": comment never closed");
      for (size_t k = i; k < end; ++k) line += s[k] == '\n';
      i = end + 2;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' || s[j] == '.')) ++j;
      out.push_back({s.substr(i, j - i), line});
      i = j;
    } else if (std::strchr("{}[];", c)) {
      out.push_back({std::string(1, c), line});
      ++i;
    } else {
      throw SchemaError(name + ":" + std::to_string(line) + ": unexpected '" + std::string(1, c) + "'");
    }
  }
  return out;
}

// Big-endian reads with bounds; every failure says what was cut short.
struct Reader {
  const uint8_t* p;
  int size;
  int at = 0;
  std::string error;

  bool need(int n, const std::string& what) {
    if (n < 0 || size - at < n) {
      if (error.empty()) error = what + ": message cut short at byte " + std::to_string(at);
      return false;
    }
    return true;
  }
  uint64_t big(int n) {
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | p[at + i];
    at += n;
    return v;
  }
};

}  // namespace

int64_t lcm_hash_update(int64_t v, char c) {
  // ((v << 8) ^ (v >> 55)) + c, on the bits as lcm-gen computes them (an arithmetic shift right).
  const uint64_t u = static_cast<uint64_t>(v);
  const uint64_t shifted = (u << 8) ^ static_cast<uint64_t>(v >> 55);
  return static_cast<int64_t>(shifted + static_cast<uint64_t>(static_cast<int64_t>(c)));
}

int64_t lcm_hash_string(int64_t v, const std::string& s) {
  v = lcm_hash_update(v, static_cast<char>(s.size()));
  for (const char c : s) v = lcm_hash_update(v, c);
  return v;
}

void LcmSchema::add(const std::string& text, const std::string& name) {
  std::map<int, std::string> comments;
  const std::vector<Token> t = tokenize(text, name, comments);
  size_t i = 0;
  auto where = [&](size_t k) { return name + ":" + std::to_string(k < t.size() ? t[k].line : (t.empty() ? 1 : t.back().line)); };
  auto expect = [&](const std::string& what) {
    if (i >= t.size() || t[i].text != what) throw SchemaError(where(i) + ": expected '" + what + "'");
    ++i;
  };
  auto word = [&](const char* what) {
    if (i >= t.size() || !(std::isalpha(static_cast<unsigned char>(t[i].text[0])) || t[i].text[0] == '_'))
      throw SchemaError(where(i) + ": expected " + what);
    return t[i++].text;
  };
  std::string package;
  while (i < t.size()) {
    if (t[i].text == "package") {
      ++i;
      package = word("a package name");
      expect(";");
      continue;
    }
    expect("struct");
    LcmStruct s;
    s.name = (package.empty() ? "" : package + ".") + word("a struct name");
    expect("{");
    while (i < t.size() && t[i].text != "}") {
      if (t[i].text == "const") throw SchemaError(where(i) + ": const members are not supported by the log tools");
      LcmMember m;
      m.type = word("a member type");
      if (!is_primitive(m.type) && m.type.find('.') == std::string::npos && !package.empty()) m.type = package + "." + m.type;
      m.name = word("a member name");
      while (i < t.size() && t[i].text == "[") {
        ++i;
        if (i >= t.size()) throw SchemaError(where(i) + ": array size missing");
        LcmDimension d;
        d.size = t[i++].text;
        d.constant = std::isdigit(static_cast<unsigned char>(d.size[0])) != 0;
        if (!d.constant) {
          bool found = false;
          for (const auto& earlier : s.members) found = found || (earlier.name == d.size && earlier.dims.empty());
          if (!found) throw SchemaError(where(i) + ": array size '" + d.size + "' is not an earlier member of " + s.name);
        }
        m.dims.push_back(d);
        expect("]");
      }
      const auto comment = i < t.size() ? comments.find(t[i].line) : comments.end();  // on the line of its ';'
      if (comment != comments.end()) m.comment = comment->second;
      expect(";");
      s.members.push_back(m);
    }
    expect("}");
    int64_t v = 0x12345678;
    for (const auto& m : s.members) {
      v = lcm_hash_string(v, m.name);
      if (is_primitive(m.type)) v = lcm_hash_string(v, m.type);
      v = lcm_hash_update(v, static_cast<char>(m.dims.size()));
      for (const auto& d : m.dims) {
        v = lcm_hash_update(v, d.constant ? 0 : 1);  // LCM_CONST = 0, LCM_VAR = 1
        v = lcm_hash_string(v, d.size);
      }
    }
    s.base_hash = v;
    if (structs_.count(s.name)) throw SchemaError(where(i) + ": struct " + s.name + " defined twice");
    structs_[s.name] = s;
  }
}

void LcmSchema::finish() {
  // The generated _computeHash: base plus the members' struct hashes (a struct met again on the
  // way down counts 0), rotated left by one.
  std::function<uint64_t(const LcmStruct&, std::vector<std::string>&)> hash = [&](const LcmStruct& s, std::vector<std::string>& parents) -> uint64_t {
    for (const auto& p : parents)
      if (p == s.name) return 0;
    parents.push_back(s.name);
    uint64_t h = static_cast<uint64_t>(s.base_hash);
    for (const auto& m : s.members) {
      if (is_primitive(m.type)) continue;
      const LcmStruct* child = find(m.type);
      if (!child) throw SchemaError(s.name + "." + m.name + ": unknown type " + m.type);
      h += hash(*child, parents);
    }
    parents.pop_back();
    return (h << 1) + ((h >> 63) & 1);
  };
  by_fingerprint_.clear();
  for (auto& [name, s] : structs_) {
    std::vector<std::string> parents;
    s.fingerprint = hash(s, parents);
    by_fingerprint_[s.fingerprint] = name;
  }
}

const LcmStruct* LcmSchema::find(const std::string& full_name) const {
  const auto it = structs_.find(full_name);
  return it == structs_.end() ? nullptr : &it->second;
}

const LcmStruct* LcmSchema::by_fingerprint(uint64_t fingerprint) const {
  const auto it = by_fingerprint_.find(fingerprint);
  return it == by_fingerprint_.end() ? nullptr : find(it->second);
}

const LcmStruct* LcmSchema::type_of(const uint8_t* data, int size) const {
  if (size < 8) return nullptr;
  uint64_t f = 0;
  for (int i = 0; i < 8; ++i) f = (f << 8) | data[i];
  return by_fingerprint(f);
}

namespace {

nlohmann::ordered_json read_primitive(Reader& r, const std::string& type, const std::string& field) {
  if (type == "string") {
    if (!r.need(4, field)) return nullptr;
    const int32_t n = static_cast<int32_t>(r.big(4));
    if (n < 1 || !r.need(n, field)) {
      if (r.error.empty()) r.error = field + ": bad string length " + std::to_string(n);
      return nullptr;
    }
    std::string s(reinterpret_cast<const char*>(r.p + r.at), static_cast<size_t>(n - 1));
    r.at += n;
    return s;
  }
  if (type == "boolean" || type == "int8_t" || type == "byte") {
    if (!r.need(1, field)) return nullptr;
    const uint8_t b = static_cast<uint8_t>(r.big(1));
    if (type == "boolean") return b != 0;
    if (type == "byte") return b;
    return static_cast<int8_t>(b);
  }
  const int n = type == "int16_t" ? 2 : (type == "int32_t" || type == "float") ? 4 : 8;
  if (!r.need(n, field)) return nullptr;
  const uint64_t v = r.big(n);
  if (type == "int16_t") return static_cast<int16_t>(v);
  if (type == "int32_t") return static_cast<int32_t>(v);
  if (type == "int64_t") return static_cast<int64_t>(v);
  if (type == "float") {
    const uint32_t u = static_cast<uint32_t>(v);
    float f;
    std::memcpy(&f, &u, 4);
    return std::isfinite(f) ? nlohmann::ordered_json(f) : nlohmann::ordered_json(std::to_string(f));
  }
  double d;
  std::memcpy(&d, &v, 8);
  // JSON has no NaN or infinity: they are written as text, so nothing is lost silently.
  return std::isfinite(d) ? nlohmann::ordered_json(d) : nlohmann::ordered_json(std::to_string(d));
}

// Forward: a struct's fields.
bool read_struct(const LcmSchema& schema, const LcmStruct& s, Reader& r, nlohmann::ordered_json& out, int depth);

nlohmann::ordered_json read_value(const LcmSchema& schema, const LcmMember& m, Reader& r, const std::string& field, int depth) {
  if (is_primitive(m.type)) return read_primitive(r, m.type, field);
  const LcmStruct* child = schema.find(m.type);
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  if (!child || !read_struct(schema, *child, r, o, depth + 1)) return nullptr;
  return o;
}

// Reads dims[k..] of member m: nested arrays.
nlohmann::ordered_json read_array(const LcmSchema& schema, const LcmMember& m, size_t k, const nlohmann::ordered_json& so_far, Reader& r,
                                  int depth) {
  if (k == m.dims.size()) return read_value(schema, m, r, m.name, depth);
  const LcmDimension& d = m.dims[k];
  int64_t n = 0;
  if (d.constant) {
    n = std::stoll(d.size);
  } else {
    const auto& len = so_far[d.size];
    n = len.is_number_integer() ? len.get<int64_t>() : -1;
  }
  if (n < 0 || n > r.size) {  // every element takes at least a byte
    if (r.error.empty()) r.error = m.name + ": array length " + std::to_string(n) + " does not fit the message";
    return nullptr;
  }
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int64_t i = 0; i < n && r.error.empty(); ++i) a.push_back(read_array(schema, m, k + 1, so_far, r, depth));
  return a;
}

bool read_struct(const LcmSchema& schema, const LcmStruct& s, Reader& r, nlohmann::ordered_json& out, int depth) {
  if (depth > 16) {
    r.error = s.name + ": nested too deep";
    return false;
  }
  for (const auto& m : s.members) {
    out[m.name] = m.dims.empty() ? read_value(schema, m, r, m.name, depth) : read_array(schema, m, 0, out, r, depth);
    if (!r.error.empty()) return false;
  }
  return true;
}

}  // namespace

std::optional<nlohmann::ordered_json> LcmSchema::decode(const uint8_t* data, int size, std::string& error) const {
  const LcmStruct* s = type_of(data, size);
  if (!s) {
    error = size < 8 ? "shorter than a fingerprint" : "unknown fingerprint";
    return std::nullopt;
  }
  Reader r{data, size, 8, {}};
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  if (!read_struct(*this, *s, r, out, 0)) {
    error = s->name + ": " + r.error;
    return std::nullopt;
  }
  if (r.at != size) {
    error = s->name + ": " + std::to_string(size - r.at) + " byte(s) left over after the message";
    return std::nullopt;
  }
  return out;
}

}  // namespace forehand::logtools

#include "tools/log/lcm_schema_texts.hpp"

namespace forehand::logtools {

const LcmSchema& LcmSchema::project() {
  static const LcmSchema schema = [] {
    LcmSchema s;
    for (const auto& t : schema_texts()) s.add(t.text, std::string("lcmtypes/") + t.file);
    s.finish();
    return s;
  }();
  return schema;
}

}  // namespace forehand::logtools
