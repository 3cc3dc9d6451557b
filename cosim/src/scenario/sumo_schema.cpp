// SUMO's XML schemas as a table of element -> attributes, for checking crowd keys' attribute names.

#include "cosim/route_overrides.h"
#include "cosim/edit_distance.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <memory>
#include <string_view>

namespace cosim {
namespace {

namespace fs = std::filesystem;

// "xsd:complexType" -> "complexType": SUMO's schemas use the "xsd" prefix, others "xs" or none.
std::string_view local(std::string_view name) {
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

struct Definitions {
  std::map<std::string, pugi::xml_node> complex_types;
  std::map<std::string, pugi::xml_node> attribute_groups;
  std::vector<pugi::xml_node> elements;  // every named element declaration, global or local
};

void collect(const pugi::xml_node& node, Definitions& defs) {
  for (pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::string_view tag = local(child.name());
    const pugi::xml_attribute name = child.attribute("name");
    if (tag == "complexType" && name) defs.complex_types.emplace(name.value(), child);
    if (tag == "attributeGroup" && name) defs.attribute_groups.emplace(name.value(), child);
    if (tag == "element" && name) defs.elements.push_back(child);
    collect(child, defs);
  }
}

class AttributeReader {
 public:
  explicit AttributeReader(const Definitions& defs) : defs_(defs) {}

  // The attributes `node` (a complexType, attributeGroup, complexContent, extension, …) declares. Element
  // content (sequence, choice, nested elements) is not descended into: those are the children's.
  void read(const pugi::xml_node& node, std::set<std::string>& out, bool& any) {
    if (!visiting_.insert(node.internal_object()).second) return;  // a cycle of base types or groups
    for (pugi::xml_node child : node.children()) {
      if (child.type() != pugi::node_element) continue;
      const std::string_view tag = local(child.name());
      if (tag == "attribute") {
        const char* name = child.attribute("name") ? child.attribute("name").value() : child.attribute("ref").value();
        if (*name != '\0') out.insert(std::string(local(name)));
      } else if (tag == "anyAttribute") {
        any = true;
      } else if (tag == "attributeGroup") {
        const auto group = defs_.attribute_groups.find(std::string(local(child.attribute("ref").value())));
        if (group != defs_.attribute_groups.end()) read(group->second, out, any);
      } else if (tag == "complexContent" || tag == "simpleContent") {
        read(child, out, any);
      } else if (tag == "extension" || tag == "restriction") {
        const auto base = defs_.complex_types.find(std::string(local(child.attribute("base").value())));
        if (base != defs_.complex_types.end()) read(base->second, out, any);
        read(child, out, any);
      }
    }
    visiting_.erase(node.internal_object());
  }

 private:
  const Definitions& defs_;
  std::set<const void*> visiting_;
};

}  // namespace

SumoSchema read_sumo_schema(const std::vector<fs::path>& roots) {
  SumoSchema schema;
  std::vector<std::unique_ptr<pugi::xml_document>> documents;
  Definitions defs;
  std::vector<fs::path> pending(roots.begin(), roots.end());
  std::set<fs::path> seen;
  while (!pending.empty()) {
    const fs::path path = fs::absolute(pending.back()).lexically_normal();
    pending.pop_back();
    if (!seen.insert(path).second) continue;
    auto doc = std::make_unique<pugi::xml_document>();
    const pugi::xml_parse_result result = doc->load_file(path.c_str());
    if (!result)
      throw CrowdOverrideError("SUMO's XML schema " + path.string() + " " +
                               (result.status == pugi::status_file_not_found ? std::string("does not exist")
                                                                             : std::string("does not parse: ") + result.description()));
    schema.files.push_back(path);
    for (pugi::xml_node child : doc->document_element().children()) {
      const std::string_view tag = local(child.name());
      if ((tag == "include" || tag == "import") && child.attribute("schemaLocation"))
        pending.push_back(path.parent_path() / child.attribute("schemaLocation").value());
    }
    collect(doc->document_element(), defs);
    documents.push_back(std::move(doc));
  }
  AttributeReader reader(defs);
  for (const pugi::xml_node& element : defs.elements) {
    const std::string name = element.attribute("name").value();
    std::set<std::string>& attributes = schema.attributes[name];
    bool any = false;
    if (const pugi::xml_attribute type = element.attribute("type")) {
      const auto it = defs.complex_types.find(std::string(local(type.value())));
      if (it != defs.complex_types.end()) reader.read(it->second, attributes, any);
    }
    for (pugi::xml_node child : element.children())
      if (local(child.name()) == "complexType") reader.read(child, attributes, any);
    if (any) schema.any_attribute.insert(name);
  }
  return schema;
}

fs::path sumo_schema_dir() {
  std::vector<fs::path> candidates;
  if (const char* home = std::getenv("SUMO_HOME"); home != nullptr && *home != '\0') candidates.push_back(fs::path(home) / "data/xsd");
#ifdef UAVCOSIM_SUMO_DATA_DIR
  candidates.push_back(fs::path(UAVCOSIM_SUMO_DATA_DIR) / "xsd");
#endif
  candidates.push_back("/usr/share/sumo/data/xsd");
  candidates.push_back("/usr/local/share/sumo/data/xsd");
  for (const fs::path& dir : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(dir / "routes_file.xsd", ec)) return fs::absolute(dir).lexically_normal();
  }
  return {};
}

const SumoSchema& sumo_input_schema() {
  static const SumoSchema schema = [] {
    const fs::path dir = sumo_schema_dir();
    if (dir.empty()) return SumoSchema{};
    std::vector<fs::path> roots{dir / "routes_file.xsd"};
    std::error_code ec;
    if (fs::is_regular_file(dir / "additional_file.xsd", ec)) roots.push_back(dir / "additional_file.xsd");
    return read_sumo_schema(roots);
  }();
  return schema;
}

std::string closest_name(const std::string& name, const std::set<std::string>& known) {
  const auto lower = [](std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
  };
  const std::string a = lower(name);
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& candidate : known) {
    const std::size_t distance = edit_distance(a, lower(candidate));
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  // A third of the name's length (at least 2 edits) is what a typo changes; farther is another word.
  const std::size_t allowed = std::max<std::size_t>(2, name.size() / 3);
  return best_distance <= allowed ? best : std::string();
}

}  // namespace cosim
