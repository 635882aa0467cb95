#include <polyblend/base/limits.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/svg_document.h>
#include "base/exact_segments.h"
#include "io/read_text.h"
#include "io/svg_path_data.h"

#include <pugixml.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace polyblend {

namespace {

// The outlines a refusal lists before it says how many more there are.
constexpr std::size_t listed_outlines = 20;
// The most elements a walk visits: through <use>, a small document can
// draw an element many times over, nested.
constexpr std::size_t max_visited_elements = 1'000'000;

using internal::is_space;

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

// The element name without a namespace prefix, or "" for an element of
// another namespace (an editor's own elements, as sodipodi:namedview).
std::string_view svg_name(const pugi::xml_node& node) {
  const std::string_view name = node.name();
  const std::size_t colon = name.find(':');
  if (colon == std::string_view::npos) return name;
  return name.substr(0, colon) == "svg" ? name.substr(colon + 1) : std::string_view();
}

// An affine map, SVG's matrix(a b c d e f): p -> (a x + c y + e, b x + d y + f).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Point_2d operator()(const Point_2d& p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // This map after m.
  Affine operator*(const Affine& m) const {
    return {a * m.a + c * m.b, b * m.a + d * m.b,     a * m.c + c * m.d,
            b * m.c + d * m.d, a * m.e + c * m.f + e, b * m.e + d * m.f + f};
  }
  // The most it stretches a length: its larger singular value.
  double stretch() const {
    const double s = a * a + b * b + c * c + d * d, det = a * d - b * c;
    return std::sqrt((s + std::sqrt(std::max(0.0, s * s - 4 * det * det))) / 2);
  }
};

// The element and line that messages name.
struct Place {
  std::string source;
  std::size_t line = 0;

  std::string name() const { return source + ":" + std::to_string(line); }
  std::string prefix() const { return name() + ": "; }
  [[noreturn]] void fail(const std::string& reason) const { throw File_error(prefix() + reason); }
};

// Numbers and words of attribute values (transform lists, points, lengths),
// with whitespace and commas between them.
class Scanner {
 public:
  Scanner(std::string_view text, Place place, std::string_view what)
      : text_(text), place_(std::move(place)), what_(what) {}

  void skip_separators() {
    while (at_ < text_.size() && (is_space(text_[at_]) || text_[at_] == ',')) ++at_;
  }
  bool at_end() {
    skip_separators();
    return at_ == text_.size();
  }
  bool at(char c) {
    while (at_ < text_.size() && is_space(text_[at_])) ++at_;
    if (at_ < text_.size() && text_[at_] == c) return ++at_, true;
    return false;
  }
  std::string_view word() {
    skip_separators();
    const std::size_t begin = at_;
    while (at_ < text_.size() && std::isalpha(static_cast<unsigned char>(text_[at_]))) ++at_;
    return text_.substr(begin, at_ - begin);
  }
  std::optional<double> number() {
    skip_separators();
    double value = 0;
    const auto [end, ec] = internal::read_double(text_.data() + at_, text_.data() + text_.size(), value);
    if (ec == std::errc::result_out_of_range) fail("a number beyond the range of doubles");
    if (ec != std::errc() || !std::isfinite(value)) return std::nullopt;
    at_ = static_cast<std::size_t>(end - text_.data());
    return value;
  }
  double required_number() {
    if (auto value = number()) return *value;
    fail("expected a number");
  }
  std::string_view rest() { return text_.substr(at_); }
  std::size_t position() {
    skip_separators();
    return at_;
  }
  [[noreturn]] void fail(const std::string& reason) const { fail(reason, at_); }
  [[noreturn]] void fail(const std::string& reason, std::size_t at) const {
    place_.fail(std::string(what_) + " \"" + std::string(text_) + "\": " + reason + " at character " +
                std::to_string(at + 1));
  }

 private:
  std::string_view text_;
  Place place_;
  std::string_view what_;
  std::size_t at_ = 0;
};

// SVG 1.1 section 7.6: transform functions, applied right to left.
Affine parse_transform(std::string_view text, const Place& place) {
  Scanner scan(text, place, "transform");
  Affine result;
  while (!scan.at_end()) {
    const std::size_t begin = scan.position();
    const std::string name(scan.word());
    if (!scan.at('(')) scan.fail(name.empty() ? "expected a transform function" : "expected '(' after " + name);
    std::vector<double> v;
    while (!scan.at(')')) v.push_back(scan.required_number());
    auto arguments = [&](std::initializer_list<std::size_t> counts) {
      if (std::find(counts.begin(), counts.end(), v.size()) == counts.end())
        scan.fail(name + " with " + std::to_string(v.size()) + " arguments", begin);
    };
    const double radians = v.empty() ? 0 : v[0] * std::acos(-1.0) / 180;
    Affine m;
    if (name == "matrix") {
      arguments({6});
      m = {v[0], v[1], v[2], v[3], v[4], v[5]};
    } else if (name == "translate") {
      arguments({1, 2});
      m.e = v[0], m.f = v.size() == 2 ? v[1] : 0;
    } else if (name == "scale") {
      arguments({1, 2});
      m.a = v[0], m.d = v.size() == 2 ? v[1] : v[0];
    } else if (name == "rotate") {
      arguments({1, 3});
      const Affine turn{std::cos(radians), std::sin(radians), -std::sin(radians), std::cos(radians), 0, 0};
      if (v.size() == 1)
        m = turn;
      else
        m = Affine{1, 0, 0, 1, v[1], v[2]} * turn * Affine{1, 0, 0, 1, -v[1], -v[2]};
    } else if (name == "skewX") {
      arguments({1});
      m.c = std::tan(radians);
    } else if (name == "skewY") {
      arguments({1});
      m.b = std::tan(radians);
    } else {
      scan.fail("unknown transform function '" + name + "'", begin);
    }
    result = result * m;
  }
  return result;
}

// The properties that decide whether a shape is filled.
const std::set<std::string, std::less<>> drawing_properties{"fill",       "fill-opacity", "fill-rule",
                                                            "visibility", "display",      "opacity"};

using Declarations = std::map<std::string, std::string, std::less<>>;

// "name: value; ..." of a style attribute or a rule, the properties above only.
Declarations parse_declarations(std::string_view text) {
  Declarations out;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find(';'), text.size());
    const std::string_view declaration = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    const std::size_t colon = declaration.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view name = trimmed(declaration.substr(0, colon));
    std::string_view value = trimmed(declaration.substr(colon + 1));
    if (const std::size_t bang = value.find("!important"); bang != std::string_view::npos)
      value = trimmed(value.substr(0, bang));
    if (drawing_properties.count(name)) out[std::string(name)] = std::string(value);
  }
  return out;
}

std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> out;
  while (!(text = trimmed(text)).empty()) {
    std::size_t end = 0;
    while (end < text.size() && !is_space(text[end])) ++end;
    out.push_back(text.substr(0, end));
    text.remove_prefix(end);
  }
  return out;
}

// A compound selector without combinators: an element name or '*', then
// classes and ids, as `path.frame#outer`.
struct Selector {
  std::string element;
  std::vector<std::string> classes, ids;

  bool matches(const pugi::xml_node& node) const {
    if (!element.empty() && element != "*" && svg_name(node) != element) return false;
    for (const std::string& id : ids)
      if (id != node.attribute("id").value()) return false;
    const std::vector<std::string_view> own = words(node.attribute("class").value());
    return std::all_of(classes.begin(), classes.end(),
                       [&](const std::string& c) { return std::find(own.begin(), own.end(), c) != own.end(); });
  }
  // CSS specificity: ids, then classes, then element names.
  std::array<std::size_t, 3> specificity() const {
    return {ids.size(), classes.size(), element.empty() || element == "*" ? 0u : 1u};
  }
};

std::optional<Selector> parse_selector(std::string_view text) {
  auto name = [&] {
    std::size_t end = 0;
    while (end < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '-' || text[end] == '_'))
      ++end;
    std::string out(text.substr(0, end));
    text.remove_prefix(end);
    return out;
  };
  Selector selector;
  if (!text.empty() && text.front() == '*') {
    selector.element = "*";
    text.remove_prefix(1);
  } else {
    selector.element = name();
  }
  while (!text.empty()) {
    const char kind = text.front();
    text.remove_prefix(1);
    const std::string n = name();
    if (n.empty() || (kind != '.' && kind != '#')) return std::nullopt;
    (kind == '.' ? selector.classes : selector.ids).push_back(n);
  }
  if (selector.element.empty() && selector.classes.empty() && selector.ids.empty()) return std::nullopt;
  return selector;
}

struct Rule {
  Selector selector;
  Declarations declarations;
};

// What an element passes on to its content: its transform, the inherited
// fill and visibility, why nothing inside is drawn, if so, and whether it
// is the element chosen by id.
struct Drawing {
  Affine transform;
  bool filled = true;  // fill is not none or transparent
  bool fill_opacity_zero = false;
  bool even_odd = false;  // fill-rule: evenodd; else nonzero
  bool hidden = false;    // visibility: hidden
  std::string not_drawn;  // display: none, opacity 0, inside <defs>
  bool selected = false;  // inside the element that Svg_file_options::id names

  std::string reason() const {
    if (!not_drawn.empty()) return not_drawn;
    if (!filled) return "fill none";
    if (fill_opacity_zero) return "fill-opacity 0";
    if (hidden) return "visibility hidden";
    return "";
  }
};

bool is_zero_opacity(std::string_view value) {
  double number = 1;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), number);
  return ec == std::errc() && number <= 0;  // "0", "0%", "0.0"
}

// One outline of a shape element, numbered in document order.
struct Outline {
  Polygon_2d points;
  std::string element;  // <path id="heart"> on line 4
  std::size_t subpath = 0, subpaths = 0;
  std::string not_drawn;  // Drawing::reason, or "encloses no area"
  bool selected = false;
  double area = 0;
  std::size_t drawn_by = 0;  // the shape element (or its use) that drew it, numbered in document order
  bool even_odd = false;     // its element's fill-rule is evenodd
};

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string listing(const std::vector<Outline>& outlines, const std::vector<std::size_t>& numbers) {
  std::string out;
  for (std::size_t k = 0; k < numbers.size() && k < listed_outlines; ++k) {
    const Outline& o = outlines[numbers[k]];
    out += "\n  #" + std::to_string(numbers[k]) + " " + o.element;
    if (o.subpaths > 1) out += ", subpath " + std::to_string(o.subpath + 1) + " of " + std::to_string(o.subpaths);
    out += ": " + std::to_string(o.points.size()) + " vertices, area " + format_number(o.area);
    if (!o.not_drawn.empty()) out += " (not drawn: " + o.not_drawn + ")";
  }
  if (numbers.size() > listed_outlines) out += "\n  and " + std::to_string(numbers.size() - listed_outlines) + " more";
  return out;
}

class Document_reader {
 public:
  Document_reader(const std::string& text, const std::string& source, const Svg_file_options& options)
      : text_(text), source_(source), options_(options) {
    for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 1))
      newlines_.push_back(at);
  }

  Polygon_2d read() {
    parse();
    return chosen();
  }

  Shape_2d read_shape() {
    parse();
    return chosen_shape();
  }

 private:
  void parse() {
    pugi::xml_document document;
    const pugi::xml_parse_result parsed =
        document.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!parsed)
      throw File_error(source_ + ":" + std::to_string(line_at(static_cast<std::size_t>(parsed.offset))) +
                       ": not well-formed XML: " + parsed.description());
    const pugi::xml_node root = document.document_element();
    if (svg_name(root) != "svg") place(root).fail("the root element is <" + std::string(root.name()) + ">, not <svg>");
    read_style_sheets(document);
    walk(root, Drawing{}, 0);
  }

  std::size_t line_at(std::size_t offset) const {
    return 1 +
           static_cast<std::size_t>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) - newlines_.begin());
  }
  Place place(const pugi::xml_node& node) const {
    const std::ptrdiff_t offset = node.offset_debug();
    return {source_, offset < 0 ? 0 : line_at(static_cast<std::size_t>(offset))};
  }

  // The rules of every <style> sheet, found by an iterative traversal that
  // also bounds the depth for the recursive walk. A rule whose selector the
  // reader does not follow is refused if it sets a drawing property:
  // ignoring it could draw what the document hides.
  void read_style_sheets(pugi::xml_document& document) {
    struct Styles : pugi::xml_tree_walker {
      std::vector<pugi::xml_node> found;
      std::map<std::string, pugi::xml_node, std::less<>>& ids;
      bool too_deep = false;
      explicit Styles(std::map<std::string, pugi::xml_node, std::less<>>& ids) : ids(ids) {}
      bool for_each(pugi::xml_node& node) override {
        if (depth() > static_cast<int>(max_svg_depth)) return !(too_deep = true);
        if (node.type() != pugi::node_element) return true;
        if (svg_name(node) == "style") found.push_back(node);
        if (const char* id = node.attribute("id").value(); *id) ids.emplace(id, node);  // the first of an id
        return true;
      }
    } styles(ids_);
    document.traverse(styles);
    if (styles.too_deep)
      throw File_error(source_ + ": elements nested more than " + std::to_string(max_svg_depth) + " deep");
    for (const pugi::xml_node& style : styles.found) read_style_sheet(style);
  }

  void read_style_sheet(const pugi::xml_node& style) {
    std::string sheet;
    for (const pugi::xml_node& child : style.children())
      if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) sheet += child.value();
    for (std::size_t open = sheet.find("/*"); open != std::string::npos; open = sheet.find("/*", open)) {
      const std::size_t close = sheet.find("*/", open + 2);
      sheet.erase(open, close == std::string::npos ? std::string::npos : close + 2 - open);
    }
    const Place where = place(style);
    std::string_view rest = sheet;
    while (!trimmed(rest).empty()) {
      const std::size_t brace = rest.find('{');
      if (brace == std::string_view::npos)
        where.fail("<style>: expected '{' after \"" + std::string(trimmed(rest)) + "\"");
      const std::string_view selectors = trimmed(rest.substr(0, brace));
      std::size_t end = brace + 1;  // at the matching '}'
      for (int depth = 1; end < rest.size(); ++end)
        if ((depth += rest[end] == '{' ? 1 : rest[end] == '}' ? -1 : 0) == 0) break;
      const std::string_view block = rest.substr(brace + 1, end - brace - 1);
      rest.remove_prefix(std::min(end + 1, rest.size()));
      if (!selectors.empty() && selectors.front() == '@') {
        // Its rules may set anything; refused if they may set a drawing property.
        for (const std::string& property : drawing_properties)
          if (block.find(property) != std::string_view::npos)
            where.fail("<style>: the at-rule \"" + std::string(selectors) + "\" may set " + property +
                       ", and polyblend does not evaluate at-rules");
        continue;
      }
      const Declarations declarations = parse_declarations(block);
      if (declarations.empty()) continue;
      const std::string sets = "\" sets " + declarations.begin()->first;
      std::string_view list = selectors;
      do {
        const std::size_t comma = std::min(list.find(','), list.size());
        const std::string_view one = trimmed(list.substr(0, comma));
        list.remove_prefix(std::min(comma + 1, list.size()));
        const std::optional<Selector> selector = parse_selector(one);
        if (!selector)
          where.fail("<style>: the selector \"" + std::string(one) + sets +
                     ", and polyblend follows element, class, id and * selectors only");
        rules_.push_back({*selector, declarations});
      } while (!list.empty());
    }
  }

  // The drawing properties of `node`: presentation attributes, then the
  // sheets' rules by specificity and order, then the style attribute.
  Declarations properties(const pugi::xml_node& node) const {
    Declarations out;
    std::map<std::string, std::array<std::size_t, 4>, std::less<>> rank;
    auto set = [&](const Declarations& declarations, std::array<std::size_t, 4> r) {
      for (const auto& [name, value] : declarations)
        if (auto it = rank.find(name); it == rank.end() || it->second <= r) out[name] = value, rank[name] = r;
    };
    Declarations attributes;
    for (const std::string& name : drawing_properties)
      if (const pugi::xml_attribute a = node.attribute(name.c_str())) attributes[name] = trimmed(a.value());
    set(attributes, {0, 0, 0, 0});
    for (const Rule& rule : rules_)
      if (rule.selector.matches(node)) {
        const auto s = rule.selector.specificity();
        set(rule.declarations, {1, s[0], s[1], s[2]});
      }
    set(parse_declarations(node.attribute("style").value()), {2, 0, 0, 0});
    return out;
  }

  Drawing drawing_of(const pugi::xml_node& node, const Drawing& parent, std::size_t depth) const {
    Drawing d = parent;
    for (const auto& [name, value] : properties(node)) {
      if (value == "inherit") continue;
      if (name == "fill") d.filled = value != "none" && value != "transparent";
      if (name == "fill-opacity") d.fill_opacity_zero = is_zero_opacity(value);
      if (name == "fill-rule") d.even_odd = value == "evenodd";
      if (name == "visibility") d.hidden = value == "hidden" || value == "collapse";
      if (name == "display" && value == "none" && d.not_drawn.empty()) d.not_drawn = "display none";
      if (name == "opacity" && is_zero_opacity(value) && d.not_drawn.empty()) d.not_drawn = "opacity 0";
    }
    if (svg_name(node) == "svg" && depth > 0) {  // a nested viewport
      if (node.attribute("viewBox")) place(node).fail("a nested <svg> with a viewBox, which polyblend does not map");
      d.transform = d.transform * Affine{1, 0, 0, 1, length(node, "x"), length(node, "y")};
    }
    if (const pugi::xml_attribute t = node.attribute("transform"))
      d.transform = d.transform * parse_transform(t.value(), place(node));
    if (!options_.id.empty() && options_.id == node.attribute("id").value()) d.selected = true;
    return d;
  }

  void walk(const pugi::xml_node& node, const Drawing& parent, std::size_t depth) {
    const std::string_view name = svg_name(node);
    static const std::set<std::string_view> containers{"svg", "g", "a"},
        shapes{"path", "polygon", "polyline", "rect", "circle", "ellipse"},
        templates{"defs", "symbol", "clipPath", "mask", "marker", "pattern"}, unread{"text", "image", "foreignObject"};
    const bool container = containers.count(name) || name == "switch";
    if (!container && !shapes.count(name) && !templates.count(name) && !unread.count(name) && name != "use") return;
    if (depth > max_svg_depth) place(node).fail("elements nested more than " + std::to_string(max_svg_depth) + " deep");
    if (++visited_ > max_visited_elements)
      throw File_error(source_ + ": the document draws more than " + std::to_string(max_visited_elements) +
                       " elements, counting each <use> of one");
    Drawing d = drawing_of(node, parent, depth);
    if (name == "use") return walk_use(node, d, depth);
    if (templates.count(name) && d.not_drawn.empty()) d.not_drawn = "inside <" + std::string(name) + ">";
    if (shapes.count(name)) return add_outlines(node, name, d);
    if (unread.count(name)) {
      if (d.not_drawn.empty() && unread_.empty())
        unread_ = place(node).prefix() + "<" + std::string(name) + "> is drawn, and polyblend reads outlines only";
      return;
    }
    for (const pugi::xml_node& child : node.children())
      if (child.type() == pugi::node_element && !svg_name(child).empty()) {
        walk(child, d, depth + 1);
        if (name == "switch") break;  // a switch draws its first child
      }
  }

  // The element a <use> refers to, drawn where the use is: moved by its x
  // and y after the use's own transform, and inheriting the use's
  // properties rather than its own ancestors'.
  void walk_use(const pugi::xml_node& use, Drawing d, std::size_t depth) {
    const Place where = place(use);
    std::string_view href = trimmed(use.attribute("href").value());
    if (href.empty()) href = trimmed(use.attribute("xlink:href").value());
    if (href.size() < 2 || href.front() != '#')
      where.fail("<use> refers to \"" + std::string(href) + "\", not to an element of this document (#id)");
    const auto target = ids_.find(href.substr(1));
    if (target == ids_.end()) where.fail("<use> refers to " + std::string(href) + ", which no element has");
    const pugi::xml_node element = target->second;
    if (std::find(uses_.begin(), uses_.end(), element) != uses_.end())
      where.fail("<use> refers to " + std::string(href) + ", which contains it");
    d.transform = d.transform * Affine{1, 0, 0, 1, length(use, "x"), length(use, "y")};
    uses_.push_back(element);
    if (svg_name(element) != "symbol") {
      walk(element, d, depth + 1);
    } else {
      if (element.attribute("viewBox")) where.fail("<use> of a <symbol> with a viewBox, which polyblend does not map");
      const Drawing symbol = drawing_of(element, d, depth + 1);
      for (const pugi::xml_node& child : element.children())
        if (child.type() == pugi::node_element && !svg_name(child).empty()) walk(child, symbol, depth + 2);
    }
    uses_.pop_back();
  }

  // A length attribute in user units; px is the only unit polyblend maps.
  double length(const pugi::xml_node& node, const char* attribute, double absent = 0) const {
    const std::string_view text = trimmed(node.attribute(attribute).value());
    if (text.empty() || text == "auto") return absent;
    Scanner scan(text, place(node), attribute);
    const double value = scan.required_number();
    const std::string_view unit = trimmed(scan.rest());
    if (!unit.empty() && unit != "px") scan.fail("the unit '" + std::string(unit) + "', where polyblend maps px only");
    return value;
  }

  // The element as path data in its own coordinates ("" draws nothing).
  std::string path_data(const pugi::xml_node& node, std::string_view name) const {
    auto n = [](double v) { return format_double(v) + " "; };
    if (name == "path") return std::string(trimmed(node.attribute("d").value()));
    if (name == "polygon" || name == "polyline") {
      Scanner scan(node.attribute("points").value(), place(node), "points");
      std::string d;
      for (std::size_t k = 0; !scan.at_end(); ++k) {
        const double x = scan.required_number();
        if (scan.at_end()) scan.fail("an x without its y");
        d += (k == 0 ? "M " : "L ") + n(x) + n(scan.required_number());
      }
      return d.empty() ? d : d + "Z";
    }
    const bool rect = name == "rect";
    const double x = length(node, rect ? "x" : "cx"), y = length(node, rect ? "y" : "cy");
    double rx = length(node, name == "circle" ? "r" : "rx", -1), ry = length(node, name == "circle" ? "r" : "ry", -1);
    if (rx < 0) rx = std::max(ry, 0.0);  // SVG's auto: the other radius
    if (ry < 0) ry = rx;
    auto arc = [&] { return "A " + n(rx) + n(ry) + "0 0 1 "; };
    if (!rect)
      return rx > 0 && ry > 0 ? "M " + n(x + rx) + n(y) + arc() + n(x - rx) + n(y) + arc() + n(x + rx) + n(y) + "Z"
                              : "";
    const double w = length(node, "width"), h = length(node, "height");
    if (!(w > 0 && h > 0)) return "";
    rx = std::min(rx, w / 2), ry = std::min(ry, h / 2);
    if (!(rx > 0 && ry > 0)) return "M " + n(x) + n(y) + "H " + n(x + w) + "V " + n(y + h) + "H " + n(x) + "Z";
    return "M " + n(x + rx) + n(y) + "H " + n(x + w - rx) + arc() + n(x + w) + n(y + ry) + "V " + n(y + h - ry) +
           arc() + n(x + w - rx) + n(y + h) + "H " + n(x + rx) + arc() + n(x) + n(y + h - ry) + "V " + n(y + ry) +
           arc() + n(x + rx) + n(y) + "Z";
  }

  void add_outlines(const pugi::xml_node& node, std::string_view name, const Drawing& d) {
    const std::string data = path_data(node, name);
    if (data.empty()) return;
    const Place where = place(node);
    const double stretch = d.transform.stretch();
    const double tolerance = options_.tolerance > 0 && stretch > 0 && std::isfinite(stretch)
                                 ? std::max(options_.tolerance / stretch, std::numeric_limits<double>::min())
                                 : options_.tolerance;
    std::vector<Polygon_2d> subpaths =
        internal::path_outlines(data, tolerance, max_file_vertices - vertices_, where.name());
    const std::string id = node.attribute("id").value();
    const std::string element =
        "<" + std::string(name) + (id.empty() ? "" : " id=\"" + id + "\"") + "> on line " + std::to_string(where.line);
    ++elements_;
    for (std::size_t k = 0; k < subpaths.size(); ++k) {
      Outline o{std::move(subpaths[k]), element, k, subpaths.size(), d.reason(), d.selected, 0, elements_, d.even_odd};
      for (Point_2d& p : o.points) {
        p = d.transform(p);
        if (options_.flip_y) p.y = 0.0 - p.y;  // not -p.y, which would turn 0 into -0
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
          where.fail("the transform takes the shape beyond the range of doubles");
      }
      o.points.erase(std::unique(o.points.begin(), o.points.end()), o.points.end());
      while (o.points.size() > 1 && o.points.back() == o.points.front()) o.points.pop_back();
      o.area = o.points.size() < 3 ? 0 : internal::absolute_area(o.points);
      if (!(o.area > 0) && o.not_drawn.empty()) o.not_drawn = "encloses no area";
      vertices_ += o.points.size();
      outlines_.push_back(std::move(o));
    }
  }

  [[noreturn]] void refuse(const std::string& reason, const std::vector<std::size_t>& numbers) const {
    throw File_error(source_ + ": " + reason + listing(outlines_, numbers));
  }

  Polygon_2d one_of(const std::vector<std::size_t>& numbers, const std::string& what) {
    if (numbers.empty()) throw File_error(source_ + ": " + what + " has no outline");
    if (numbers.size() > 1)
      refuse(what + " has " + std::to_string(numbers.size()) +
                 " outlines, and polyblend reads one outline per shape; choose one as " + source_ + "#N:",
             numbers);
    Outline& o = outlines_[numbers.front()];
    if (!(o.area > 0)) refuse("outline #" + std::to_string(numbers.front()) + " encloses no area:", numbers);
    return std::move(o.points);
  }

  // The outlines that the options choose, and the name of the choice; an
  // empty name for the document's filled outlines, of which there is one
  // at least.
  std::pair<std::vector<std::size_t>, std::string> choice() const {
    std::vector<std::size_t> all(outlines_.size()), selected, drawn;
    for (std::size_t k = 0; k < outlines_.size(); ++k) {
      all[k] = k;
      if (outlines_[k].selected) selected.push_back(k);
      if (outlines_[k].not_drawn.empty()) drawn.push_back(k);
    }
    if (options_.outline) {
      if (*options_.outline >= outlines_.size())
        refuse("there is no outline #" + std::to_string(*options_.outline) + "; the outlines are:", all);
      return {{*options_.outline}, "outline #" + std::to_string(*options_.outline)};
    }
    if (!options_.id.empty()) {
      if (!ids_.count(options_.id)) throw File_error(source_ + ": no element has the id \"" + options_.id + "\"");
      return {selected, "the element \"" + options_.id + "\""};
    }
    if (outlines_.empty())
      throw File_error(source_ + ": no shape (path, polygon, polyline, rect, circle, ellipse) has an outline");
    if (!unread_.empty()) throw File_error(unread_ + choose_one() + listing(outlines_, all));
    if (drawn.empty()) refuse("no outline is filled (strokes are not outlines)" + choose_one(), all);
    return {drawn, ""};
  }

  std::string choose_one() const { return "; choose one as " + source_ + "#N or " + source_ + "#id:"; }

  Polygon_2d chosen() {
    const auto [numbers, what] = choice();
    if (!what.empty()) return one_of(numbers, what);
    if (numbers.size() > 1)
      refuse(std::to_string(numbers.size()) +
                 " outlines are filled, and an outline is one of them (read the file as a shape with holes and "
                 "parts, as polyblend check does)" +
                 choose_one(),
             numbers);
    return std::move(outlines_[numbers.front()].points);
  }

  // The chosen outlines as one shape: the rings that enclose an area, nested
  // by exact containment, holes decided by their element's fill rule.
  Shape_2d chosen_shape() {
    const auto [numbers, what] = choice();
    std::vector<std::size_t> rings;
    for (std::size_t k : numbers)
      if (outlines_[k].area > 0) rings.push_back(k);
    if (rings.size() <= 1) return Shape_2d::of_polygon(what.empty() ? chosen() : one_of(numbers, what));
    return nested_shape(rings);
  }

  Shape_2d nested_shape(const std::vector<std::size_t>& rings) {
    const std::size_t count = rings.size();
    // around[i][j]: ring j encloses ring i (its first vertex, exactly).
    std::vector<std::vector<bool>> around(count, std::vector<bool>(count, false));
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t j = 0; j < count; ++j)
        around[i][j] = i != j && internal::inside_ring(outlines_[rings[i]].points.front(), outlines_[rings[j]].points);
    std::vector<bool> hole(count);
    std::vector<std::size_t> part(count, Shape_2d::outer);
    for (std::size_t i = 0; i < count; ++i) {
      const Outline& o = outlines_[rings[i]];
      int winding = 0, depth = 0;  // outside ring i, from the rings of its element around it
      std::size_t innermost = count;
      for (std::size_t j = 0; j < count; ++j) {
        if (!around[i][j]) continue;
        const Outline& other = outlines_[rings[j]];
        if (other.drawn_by != o.drawn_by)
          refuse("outline #" + std::to_string(rings[i]) + " lies inside the fill of outline #" +
                     std::to_string(rings[j]) +
                     ", another element's: their fills overlap, and a shape is one region with holes and parts:",
                 {rings[j], rings[i]});
        winding += turn(other.points);
        ++depth;
        if (innermost == count || around[j][innermost]) innermost = j;
      }
      const int inside = winding + turn(o.points);
      if (!o.even_odd && (winding != 0) == (inside != 0))
        refuse("outline #" + std::to_string(rings[i]) + " lies inside outline #" + std::to_string(rings[innermost]) +
                   " and turns the same way: under fill-rule nonzero the fill covers both its sides, so it bounds no "
                   "hole (turn it the other way, or use fill-rule evenodd):",
               {rings[innermost], rings[i]});
      hole[i] = o.even_odd ? depth % 2 == 1 : inside == 0;
      if (hole[i]) part[i] = innermost;
    }
    // Parts in document order, each followed by its holes.
    Shape_2d shape;
    std::vector<std::size_t> index(count);
    for (std::size_t i = 0; i < count; ++i) {
      if (hole[i]) continue;
      index[i] = shape.rings.size();
      shape.rings.push_back(outlines_[rings[i]].points);
      shape.part_of.push_back(Shape_2d::outer);
      for (std::size_t h = 0; h < count; ++h)
        if (hole[h] && part[h] == i) {
          shape.rings.push_back(outlines_[rings[h]].points);
          shape.part_of.push_back(index[i]);
        }
    }
    return shape;
  }

  // +1 for a ring that turns counterclockwise, -1 for one that turns clockwise.
  static int turn(const Polygon_2d& ring) { return polyblend::signed_area(ring) > 0 ? 1 : -1; }

  const std::string& text_;
  const std::string& source_;
  const Svg_file_options& options_;
  std::vector<std::size_t> newlines_;
  std::vector<Rule> rules_;
  std::vector<Outline> outlines_;
  std::size_t elements_ = 0;
  std::size_t vertices_ = 0;
  std::string unread_;
  std::map<std::string, pugi::xml_node, std::less<>> ids_;
  std::vector<pugi::xml_node> uses_;  // the elements that the <use>s being walked refer to
  std::size_t visited_ = 0;
};

}  // namespace

namespace {

void check_options(const Svg_file_options& options) {
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance))
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "Svg_file_options::tolerance must be finite and >= 0");
  if (!options.id.empty() && options.outline)
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "Svg_file_options: choose an outline by id or by number, not both");
}

// The document of `in` read by `read`, one of Document_reader's readings.
template <class Result>
Result read_document(std::istream& in, const std::string& source, const Svg_file_options& options,
                     Result (Document_reader::*read)()) {
  check_options(options);
  const std::string text = internal::read_text(in, source);
  Document_reader reader(text, source, options);
  return (reader.*read)();
}

}  // namespace

Polygon_2d read_svg_document(std::istream& in, const std::string& source, const Svg_file_options& options) {
  return read_document(in, source, options, &Document_reader::read);
}

Polygon_2d read_svg_file(const std::string& path, const Svg_file_options& options) {
  std::ifstream in = internal::open_for_reading(path);
  return read_svg_document(in, path, options);
}

Shape_2d read_svg_shape_document(std::istream& in, const std::string& source, const Svg_file_options& options) {
  return read_document(in, source, options, &Document_reader::read_shape);
}

Shape_2d read_svg_shape_file(const std::string& path, const Svg_file_options& options) {
  std::ifstream in = internal::open_for_reading(path);
  return read_svg_shape_document(in, path, options);
}

}  // namespace polyblend
