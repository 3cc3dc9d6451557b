#include "cosim/route_overrides.h"

#include <pugixml.hpp>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <string_view>

namespace cosim {
namespace {

namespace fs = std::filesystem;

std::string trimmed(std::string_view text) {
  const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return std::string(text);
}

// SUMO 1.15 splits a file list at commas only and trims each name (Option_StringVector::set).
std::vector<std::string> split_list(std::string_view value) {
  std::vector<std::string> names;
  while (true) {
    const std::size_t comma = value.find(',');
    std::string name = trimmed(value.substr(0, comma));
    if (!name.empty()) names.push_back(std::move(name));
    if (comma == std::string_view::npos) break;
    value.remove_prefix(comma + 1);
  }
  return names;
}

// "line:column" of byte `offset` of `text`, for parser messages.
std::string line_column(const std::string& text, std::ptrdiff_t offset) {
  const auto end = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text.size())));
  long line = 1, column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// The whole file, decompressed if it is gzip (zlib reads plain files unchanged).
std::string read_maybe_gzipped(const fs::path& path, const std::string& listed_in) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw CrowdOverrideError(path.string() + " (" + listed_in + ") does not exist or is not a regular file");
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) throw CrowdOverrideError("cannot open " + path.string() + " (" + listed_in + ")");
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const int got = gzread(file, buffer, sizeof buffer);
    if (got < 0) {
      int code = 0;
      const std::string message = gzerror(file, &code);
      gzclose(file);
      throw CrowdOverrideError("cannot read " + path.string() + " (" + listed_in + "): " + message);
    }
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
  }
  gzclose(file);
  return text;
}

// Elements of a document in document order.
template <class Visit>
void for_each_element(const pugi::xml_document& doc, Visit visit) {
  pugi::xml_node node = doc.first_child();
  while (node) {
    if (node.type() == pugi::node_element) visit(node);
    if (node.first_child()) {
      node = node.first_child();
      continue;
    }
    while (node && !node.next_sibling()) node = node.parent();
    if (node) node = node.next_sibling();
  }
}

class StringWriter : public pugi::xml_writer {
 public:
  void write(const void* data, std::size_t size) override { text.append(static_cast<const char*>(data), size); }
  std::string text;
};

std::string printed(const pugi::xml_node& node, pugi::xml_encoding encoding) {
  StringWriter writer;
  node.print(writer, "", pugi::format_raw, encoding);
  return std::move(writer.text);
}

bool is_xml_name(const std::string& name) {
  if (name.empty()) return false;
  const auto start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_' || c == ':'; };
  if (!start(name.front())) return false;
  return std::all_of(name.begin(), name.end(), [&](char c) {
    return start(c) || std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '.';
  });
}

// A path attribute SUMO resolves against the file's own folder, and not one of OutputDevice's special
// names (stdout, a socket "host:port", …).
bool is_relative_path_value(const std::string& value) {
  if (value.empty() || value.find(':') != std::string::npos) return false;
  std::string lower = value;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "stdout" || lower == "stderr" || lower == "-" || lower == "nul") return false;
  return fs::path(value).is_relative();
}

std::string joined(const std::vector<std::string>& items, std::size_t shown = 12) {
  std::string text;
  for (std::size_t i = 0; i < items.size() && i < shown; ++i) text += (i > 0 ? ", " : "") + items[i];
  if (items.size() > shown) text += ", … (" + std::to_string(items.size() - shown) + " more)";
  return text;
}

// SUMO 1.15 loads an element with an attribute it does not know without a word, so a misspelt key would
// change nothing: refuse what its schema does not declare. An element the schema does not declare (or no
// schema at all) cannot be checked and is accepted, as SUMO accepts it.
void check_attribute_is_known(const CrowdOverride& o, const SumoSchema& schema) {
  const auto it = schema.attributes.find(o.element);
  if (it == schema.attributes.end() || schema.any_attribute.count(o.element) > 0 || it->second.count(o.attribute) > 0) return;
  std::string files;
  for (const fs::path& file : schema.files) files += (files.empty() ? "" : ", ") + file.string();
  std::string message = o.where + ": " + o.key() + ": SUMO does not know the attribute '" + o.attribute + "' of <" + o.element + ">";
  if (const std::string close = closest_name(o.attribute, it->second); !close.empty()) message += " (did you mean " + close + "?)";
  message += "; the attributes <" + o.element + "> has: " + joined({it->second.begin(), it->second.end()}, it->second.size()) +
             " (from SUMO's XML schema: " + files + ")";
  throw CrowdOverrideError(message);
}

}  // namespace

std::string CrowdOverride::key() const {
  std::string text = "crowd.";
  text += element;
  text += '.';
  text += id;
  text += '.';
  text += attribute;
  return text;
}

std::vector<SumoInputFile> sumo_input_files(const fs::path& sumocfg) {
  pugi::xml_document doc;
  const pugi::xml_parse_result result = doc.load_file(sumocfg.c_str());
  if (!result)
    throw CrowdOverrideError("crowd keys read the SUMO configuration " + sumocfg.string() + ", which " +
                             (result.status == pugi::status_file_not_found ? std::string("does not exist")
                                                                           : std::string("does not parse: ") + result.description()));
  // SUMO reads an option from any element of that name with a `value`; the last one counts.
  std::map<std::string, std::string> lists;
  for_each_element(doc, [&](const pugi::xml_node& node) {
    const std::string name = node.name();
    if ((name == "route-files" || name == "additional-files") && node.attribute("value")) lists[name] = node.attribute("value").value();
  });
  std::vector<SumoInputFile> files;
  for (const char* option : {"route-files", "additional-files"}) {
    const auto it = lists.find(option);
    if (it == lists.end()) continue;
    for (const std::string& name : split_list(it->second)) {
      const fs::path path(name);
      files.push_back({option, name, fs::absolute(path.is_relative() ? sumocfg.parent_path() / path : path).lexically_normal()});
    }
  }
  return files;
}

std::optional<std::string> sets_input_files(const std::vector<std::string>& args) {
  for (const std::string& arg : args) {
    for (const char* option : {"-r", "--route-files", "-a", "--additional-files"}) {
      const std::string_view text = arg;
      if (text == option || (text.starts_with(option) && text.substr(std::string_view(option).size()).starts_with('=')))
        return arg;
    }
  }
  return std::nullopt;
}

struct CrowdDocuments::Impl {
  struct Document {
    pugi::xml_document xml;
    pugi::xml_encoding encoding = pugi::encoding_utf8;
    std::optional<std::string> prolog;  // the original text before the root element, when it can be cut out
    std::string trailing;               // the original blanks after the last '>'
    // Path attributes made absolute at read time, with their original text (what `previous` reports).
    std::map<pugi::xml_attribute, std::string> original_paths;
    bool changed = false;
  };
  fs::path sumocfg;
  std::vector<SumoInputFile> files;
  std::vector<std::unique_ptr<Document>> documents;
  std::vector<std::string> written;  // per file, "" when unchanged
};

CrowdDocuments::CrowdDocuments(const fs::path& sumocfg, std::vector<SumoInputFile> files) : impl_(std::make_unique<Impl>()) {
  impl_->sumocfg = sumocfg;
  impl_->files = std::move(files);
  for (const SumoInputFile& file : impl_->files) {
    const std::string listed_in = "listed in " + file.option + " of " + sumocfg.string();
    const std::string text = read_maybe_gzipped(file.path, listed_in);
    auto document = std::make_unique<Impl::Document>();
    // parse_ws_pcdata keeps the indentation, parse_full the declaration, comments and PIs.
    const pugi::xml_parse_result result =
        document->xml.load_buffer(text.data(), text.size(), pugi::parse_full | pugi::parse_ws_pcdata);
    if (!result)
      throw CrowdOverrideError(file.path.string() + ":" + line_column(text, result.offset) + ": not well-formed XML (" +
                               result.description() + "), " + listed_in);
    document->encoding = result.encoding;
    const pugi::xml_node root = document->xml.document_element();
    if (!root) throw CrowdOverrideError(file.path.string() + ": no root element, " + listed_in);
    // pugixml drops the blanks between top-level nodes: copy the prolog as it is (offsets are into
    // `text` only for UTF-8, which pugixml parses without converting).
    const std::ptrdiff_t root_at = root.offset_debug() - 1;
    if (result.encoding == pugi::encoding_utf8 && root_at >= 0 && text[static_cast<std::size_t>(root_at)] == '<')
      document->prolog = text.substr(0, static_cast<std::size_t>(root_at));
    const std::size_t last = text.find_last_of('>');
    const std::string after = last == std::string::npos ? std::string() : text.substr(last + 1);
    document->trailing = trimmed(after).empty() ? after : "\n";
    // The written file lives elsewhere: relative paths SUMO resolves against the file's folder must
    // still name the same files.
    const fs::path folder = file.path.parent_path();
    for_each_element(document->xml, [&](const pugi::xml_node& node) {
      for (pugi::xml_attribute attribute : node.attributes()) {
        const std::string name = attribute.name();
        const bool path_attribute = (name == "href" && std::string_view(node.name()) == "include") || name == "file" ||
                                    name == "output" || name == "imgFile";
        if (!path_attribute || !is_relative_path_value(attribute.value())) continue;
        document->original_paths[attribute] = attribute.value();
        attribute.set_value((folder / attribute.value()).lexically_normal().c_str());
      }
    });
    impl_->documents.push_back(std::move(document));
  }
  impl_->written.assign(impl_->files.size(), "");
}

CrowdDocuments::~CrowdDocuments() = default;
CrowdDocuments::CrowdDocuments(CrowdDocuments&&) noexcept = default;
CrowdDocuments& CrowdDocuments::operator=(CrowdDocuments&&) noexcept = default;

const std::vector<SumoInputFile>& CrowdDocuments::files() const { return impl_->files; }
bool CrowdDocuments::changed(std::size_t index) const { return impl_->documents.at(index)->changed; }
std::string CrowdDocuments::written_name(std::size_t index) const { return impl_->written.at(index); }

std::vector<CrowdChange> CrowdDocuments::apply(const std::vector<CrowdOverride>& overrides) {
  std::vector<std::pair<std::size_t, CrowdChange>> changes;  // (file index, change without `written`)
  for (const CrowdOverride& o : overrides) {
    const std::string key = o.key();
    if (o.attribute == "id")
      throw CrowdOverrideError(o.where + ": " + key + ": the id names the element and cannot be changed (it would break every reference to it)");
    if (!is_xml_name(o.attribute))
      throw CrowdOverrideError(o.where + ": " + key + ": '" + o.attribute + "' is not an XML attribute name");
    std::vector<std::string> ids_of_tag;  // for the message: the ids this tag has, in document order
    std::set<std::string> ids_seen;       // (a set beside it: a city's route file has ids by the 10,000)
    std::set<std::string> tags_with_ids;  // and the tags there are
    bool found = false;
    for (std::size_t i = 0; i < impl_->documents.size(); ++i) {
      Impl::Document& document = *impl_->documents[i];
      for_each_element(document.xml, [&](const pugi::xml_node& node) {
        const pugi::xml_attribute id = node.attribute("id");
        if (!id) return;
        tags_with_ids.insert(node.name());
        if (o.element != node.name()) return;
        if (o.id != id.value()) {
          if (ids_seen.insert(id.value()).second) ids_of_tag.emplace_back(id.value());
          return;
        }
        // Checked once the element is there: a key whose element is missing is told that first.
        if (!found) check_attribute_is_known(o, sumo_input_schema());
        found = true;
        document.changed = true;
        pugi::xml_node element = node;
        pugi::xml_attribute attribute = element.attribute(o.attribute.c_str());
        std::optional<std::string> previous;
        if (attribute) {
          const auto original = document.original_paths.find(attribute);
          previous = original != document.original_paths.end() ? original->second : std::string(attribute.value());
        } else {
          attribute = element.append_attribute(o.attribute.c_str());
        }
        attribute.set_value(o.value.c_str());
        changes.push_back({i, {key, o.value, impl_->files[i].listed, "", previous}});
      });
    }
    if (found) continue;
    std::string searched;
    for (const SumoInputFile& f : impl_->files) searched += (searched.empty() ? "" : ", ") + f.path.string();
    if (searched.empty()) searched = "none: it lists no route-files or additional-files";
    std::string message = o.where + ": " + key + ": no <" + o.element + " id=\"" + o.id + "\"> in the route and additional files of " +
                          impl_->sumocfg.string() + " (searched: " + searched + "); ";
    if (!ids_of_tag.empty()) {
      message += "the " + o.element + " ids there: " + joined(ids_of_tag);
    } else {
      message += "they have no <" + o.element + "> with an id";
      if (!tags_with_ids.empty()) message += " (elements with ids there: " + joined({tags_with_ids.begin(), tags_with_ids.end()}) + ")";
    }
    throw CrowdOverrideError(message);
  }
  // Names of the written files: the original's, without .gz; a later file whose name is taken gets "N-".
  std::set<std::string> taken;
  for (std::size_t i = 0; i < impl_->files.size(); ++i) {
    impl_->written[i].clear();
    if (!impl_->documents[i]->changed) continue;
    std::string name = impl_->files[i].path.filename().string();
    if (name.size() > 3 && name.ends_with(".gz")) name.resize(name.size() - 3);
    std::string unique = name;
    for (int n = 2; taken.count(unique) > 0; ++n) unique = std::to_string(n) + "-" + name;
    taken.insert(unique);
    impl_->written[i] = std::string(crowd_folder) + "/" + unique;
  }
  std::vector<CrowdChange> out;
  out.reserve(changes.size());
  for (auto& [index, change] : changes) {
    change.written = impl_->written[index];
    out.push_back(std::move(change));
  }
  return out;
}

std::string CrowdDocuments::text(std::size_t index) const {
  const Impl::Document& document = *impl_->documents.at(index);
  const pugi::xml_node root = document.xml.document_element();
  std::string text;
  if (document.prolog) {
    text = *document.prolog;
  } else {
    for (pugi::xml_node node = document.xml.first_child(); node != root; node = node.next_sibling())
      text += printed(node, document.encoding) + "\n";
  }
  text += printed(root, document.encoding);
  for (pugi::xml_node node = root.next_sibling(); node; node = node.next_sibling()) {
    text += '\n';
    text += printed(node, document.encoding);
  }
  text += document.trailing;
  return text;
}

void remove_crowd_files(const fs::path& out_dir) {
  const fs::path folder = out_dir / crowd_folder;
  std::ifstream manifest(folder / crowd_manifest);
  if (!manifest) return;
  std::error_code ec;
  for (std::string name; std::getline(manifest, name);) {
    // A name only: a manifest edited to reach out of crowd/ removes nothing there.
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) continue;
    fs::remove(folder / name, ec);
    if (ec) throw CrowdOverrideError("cannot remove the earlier run's " + (folder / name).string() + ": " + ec.message());
  }
  manifest.close();
  fs::remove(folder / crowd_manifest, ec);
  if (ec) throw CrowdOverrideError("cannot remove " + (folder / crowd_manifest).string() + ": " + ec.message());
  if (fs::is_empty(folder, ec) && !ec) fs::remove(folder, ec);  // the user's own files keep it otherwise
}

std::vector<std::string> write_crowd_files(const CrowdDocuments& documents, const fs::path& out_dir) {
  // An earlier run's files go even when this run changes none: SUMO does not load them, and a reader of
  // the folder would take them for this run's.
  remove_crowd_files(out_dir);
  const std::vector<SumoInputFile>& files = documents.files();
  bool any = false;
  for (std::size_t i = 0; i < files.size(); ++i) any = any || documents.changed(i);
  if (!any) return {};
  const fs::path folder = out_dir / crowd_folder;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw CrowdOverrideError("cannot create " + folder.string() + ": " + ec.message());
  {
    // The manifest first: a run that stops while writing leaves no file of its own unlisted.
    std::string names;
    for (std::size_t i = 0; i < files.size(); ++i)
      if (documents.changed(i)) names += fs::path(documents.written_name(i)).filename().string() + "\n";
    std::ofstream out(folder / crowd_manifest, std::ios::binary | std::ios::trunc);
    out << names;
    out.close();
    if (!out) throw CrowdOverrideError("cannot write " + (folder / crowd_manifest).string());
  }
  std::map<std::string, std::string> lists;  // option -> comma-separated list
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string path = files[i].path.string();
    if (documents.changed(i)) {
      const fs::path written = fs::absolute(out_dir / documents.written_name(i)).lexically_normal();
      std::ofstream out(written, std::ios::binary | std::ios::trunc);
      out << documents.text(i);
      out.close();
      if (!out) throw CrowdOverrideError("cannot write " + written.string());
      path = written.string();
    }
    if (path.find(',') != std::string::npos)
      throw CrowdOverrideError(path + ": SUMO splits file lists at commas, so a path with a comma cannot be passed to it");
    std::string& list = lists[files[i].option];
    list += (list.empty() ? "" : ",") + path;
  }
  std::vector<std::string> args;
  for (const char* option : {"route-files", "additional-files"}) {
    bool changed = false;
    for (std::size_t i = 0; i < files.size(); ++i) changed = changed || (files[i].option == option && documents.changed(i));
    if (changed) args.insert(args.end(), {std::string("--") + option, lists[option]});
  }
  return args;
}

std::vector<CrowdChange> plan_crowd_overrides(const fs::path& sumocfg, const std::vector<CrowdOverride>& overrides) {
  CrowdDocuments documents(sumocfg, sumo_input_files(sumocfg));
  return documents.apply(overrides);
}

std::vector<std::string> prepare_crowd_files(const fs::path& sumocfg, const std::vector<CrowdOverride>& overrides,
                                             const std::vector<CrowdChange>& planned, const fs::path& out_dir) {
  CrowdDocuments documents(sumocfg, sumo_input_files(sumocfg));
  if (documents.apply(overrides) != planned)
    throw CrowdOverrideError("the route or additional files of " + sumocfg.string() +
                             " changed between loading the scenario and starting SUMO: run again");
  return write_crowd_files(documents, out_dir);
}

}  // namespace cosim
