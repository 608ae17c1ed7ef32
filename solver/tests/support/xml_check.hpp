#pragma once
// A minimal XML reader for tests: enough of XML 1.0 to check that a generated file is
// well-formed (declaration, DOCTYPE, nested elements, quoted attributes, the five predefined
// entities) and to walk its tree. Throws std::runtime_error on anything malformed.

#include <cctype>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace shockbench::solver::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // character data directly inside, entities decoded, trimmed
  std::vector<XmlElement> children;

  std::vector<const XmlElement*> all(const std::string& child) const {
    std::vector<const XmlElement*> out;
    for (const auto& c : children)
      if (c.name == child) out.push_back(&c);
    return out;
  }
  const XmlElement& one(const std::string& child) const {
    const auto found = all(child);
    if (found.size() != 1)
      throw std::runtime_error(name + " has " + std::to_string(found.size()) + " <" + child + ">");
    return *found.front();
  }
};

class XmlParser {
 public:
  explicit XmlParser(std::string text) : s_(std::move(text)) {}

  XmlElement parse() {
    skip_prolog();
    XmlElement root = element();
    skip_space();
    if (pos_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML: " + what + " at offset " + std::to_string(pos_));
  }
  bool starts(const char* p) const { return s_.compare(pos_, std::strlen(p), p) == 0; }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void expect(char c) {
    if (pos_ >= s_.size() || s_[pos_] != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }
  void skip_prolog() {
    for (;;) {
      skip_space();
      if (starts("<?")) {
        const auto end = s_.find("?>", pos_);
        if (end == std::string::npos) fail("unterminated declaration");
        pos_ = end + 2;
      } else if (starts("<!DOCTYPE")) {
        const auto bracket = s_.find('[', pos_), close = s_.find('>', pos_);
        const auto end = bracket < close ? s_.find("]>", bracket) : close;
        if (end == std::string::npos) fail("unterminated DOCTYPE");
        pos_ = end + (bracket < close ? 2 : 1);
      } else {
        return;
      }
    }
  }
  std::string name() {
    const std::size_t start = pos_;
    while (pos_ < s_.size()
           && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'
               || s_[pos_] == ':' || s_[pos_] == '-' || s_[pos_] == '.'))
      ++pos_;
    if (pos_ == start) fail("expected a name");
    return s_.substr(start, pos_ - start);
  }
  std::string decode(const std::string& raw) const {
    static const std::map<std::string, char> entities{
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '<') throw std::runtime_error("XML: '<' in character data");
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const auto semi = raw.find(';', i);
      const auto it = semi == std::string::npos ? entities.end()
                                                : entities.find(raw.substr(i + 1, semi - i - 1));
      if (it == entities.end()) throw std::runtime_error("XML: unknown entity in '" + raw + "'");
      out += it->second;
      i = semi;
    }
    return out;
  }
  XmlElement element() {
    expect('<');
    XmlElement e;
    e.name = name();
    for (;;) {
      skip_space();
      if (starts("/>")) {
        pos_ += 2;
        return e;
      }
      if (starts(">")) break;
      const std::string key = name();
      skip_space();
      expect('=');
      skip_space();
      const char quote = pos_ < s_.size() ? s_[pos_] : '\0';
      if (quote != '"' && quote != '\'') fail("unquoted attribute value");
      const auto end = s_.find(quote, ++pos_);
      if (end == std::string::npos) fail("unterminated attribute value");
      if (!e.attributes.emplace(key, decode(s_.substr(pos_, end - pos_))).second)
        fail("duplicate attribute " + key);
      pos_ = end + 1;
    }
    ++pos_;  // '>'
    std::string raw;
    for (;;) {
      if (pos_ >= s_.size()) fail("unterminated element <" + e.name + ">");
      if (starts("</")) {
        pos_ += 2;
        if (name() != e.name) fail("mismatched end tag of <" + e.name + ">");
        skip_space();
        expect('>');
        break;
      }
      if (s_[pos_] == '<') {
        e.children.push_back(element());
      } else {
        raw += s_[pos_++];
      }
    }
    const auto first = raw.find_first_not_of(" \t\r\n"), last = raw.find_last_not_of(" \t\r\n");
    e.text = first == std::string::npos ? "" : decode(raw.substr(first, last - first + 1));
    return e;
  }

  std::string s_;
  std::size_t pos_ = 0;
};

}  // namespace shockbench::solver::test
