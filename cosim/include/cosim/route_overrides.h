#pragma once
/// @file route_overrides.h
/// Crowd keys: `crowd.<element>.<id>.<attribute> = value` sets one attribute of the element with that
/// tag and `id` in the SUMO input files of a scenario's .sumocfg (its `route-files` and
/// `additional-files`), so that a sweep changes the crowd without a hand-made route file per point
/// (docs/crowds.md, "Changing the crowd from the command line or a sweep").
///
/// Three steps, each its own function:
///
///     sumo_input_files(cfg)              which files: the .sumocfg's route-files and additional-files
///     CrowdDocuments(files).apply(keys)  the files in memory (plain or .gz), the keys applied to them
///     write_crowd_files(documents, out)  the changed ones written to OUT/crowd/, and the SUMO options
///                                        (--route-files, --additional-files) that load them instead
///
/// `load_scenario` runs the first two (plan_crowd_overrides), so a bad key stops a run before anything is
/// written; `open_person_source` runs all three (prepare_crowd_files) before SUMO starts.
///
/// Rules (and why):
/// - An element is found by tag and `id` anywhere in a file, in every listed file. A tag and id held
///   by several files (or twice in one) is changed in each: SUMO refuses duplicate ids of vTypes,
///   persons and flows, so such a scenario does not load anyway, and changing one of them at random
///   would be worse.
/// - An attribute the element does not spell out is added (after its other attributes): SUMO has a
///   default for what is left out (a vType without `maxSpeed` walks at 1.39 m/s), and setting it must
///   work. `crowd_overrides` in summary.json records it with `"previous": null`.
/// - A tag and id that no file holds is an error naming the key, where it came from, the files searched
///   and the ids of that tag that do exist. So is the attribute `id` (it names the element: changing it
///   breaks every reference to it) and an attribute name that is not an XML name.
/// - Only the listed files are searched, not files they `<include>`, and not the network.
/// - Lists are split at commas, blanks around a name trimmed, as SUMO 1.15 does (it does not split at
///   blanks: `value="a.rou.xml b.rou.xml"` names one file). Relative names are relative to the .sumocfg's
///   folder.
/// - A written file is the original document with only the keys' attributes changed: the declaration,
///   comments and everything before the root element are copied byte for byte, the rest is written by
///   pugixml (which may respell entities and quotes, not content). Relative `href`, `file`, `output`
///   and `imgFile` paths in it are made absolute, so that they name the files the original names from
///   its own folder. It is written uncompressed, also when the original is .gz.
/// - Determinism: the same files and keys give byte-identical written files.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim {

/// Raised for a crowd key that does not apply (unknown tag or id, bad attribute), and for an input file
/// that cannot be read or parsed; `what()` names the key, where it came from and the file(s).
class CrowdOverrideError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The attributes SUMO's XML schemas declare for each element of route and additional files: crowd
/// keys are checked against them, because SUMO 1.15 neither warns about nor refuses an attribute it does
/// not know (a misspelt `numbr` would silently leave `number` at the file's value).
struct SumoSchema {
  std::vector<std::filesystem::path> files;  ///< Every schema file read (the roots and what they include).
  /// Element name -> the attributes of every declaration of that name (a `flow` in an additional file
  /// is a calibrator's, in a route file a vehicle flow's: the union of both is accepted).
  std::map<std::string, std::set<std::string>> attributes;
  std::set<std::string> any_attribute;  ///< Elements whose schema allows any attribute (xsd:anyAttribute).
};

/// Reads `roots` and the schemas they include or import: elements' attributes from their complexType
/// (named or inline), its complexContent/simpleContent extensions and restrictions (recursively through
/// the base types) and attributeGroup references. Throws CrowdOverrideError naming a file that does not parse.
[[nodiscard]] SumoSchema read_sumo_schema(const std::vector<std::filesystem::path>& roots);

/// The folder of SUMO's schemas (`data/xsd`): $SUMO_HOME/data/xsd when it is set and has them, else the
/// data folder next to the SUMO CMake config the build found, else /usr/share/sumo/data/xsd or
/// /usr/local/share/sumo/data/xsd. Empty when none has routes_file.xsd.
[[nodiscard]] std::filesystem::path sumo_schema_dir();

/// routes_file.xsd and additional_file.xsd of sumo_schema_dir(), read once; no files when none is found.
[[nodiscard]] const SumoSchema& sumo_input_schema();

/// The closest of `known` to `name` (edit distance, ignoring case) if it is close enough to be a likely
/// misspelling, else "".
[[nodiscard]] std::string closest_name(const std::string& name, const std::set<std::string>& known);

/// The run's folder for changed input files, relative to its output folder.
inline constexpr const char* crowd_folder = "crowd";

/// The list of the files a run wrote to crowd/ (their names, one a line), in crowd/: what the next run
/// in the same folder may remove. The folder is the user's as much as the run's: their own files there
/// are never touched.
inline constexpr const char* crowd_manifest = ".uavcosim-written";

/// One crowd key.
struct CrowdOverride {
  std::string element;    ///< XML tag, e.g. "personFlow".
  std::string id;         ///< The element's `id` attribute, e.g. "premium" (may contain dots).
  std::string attribute;  ///< e.g. "number".
  std::string value;      ///< The attribute's new text, e.g. "300".
  std::string where;      ///< Where the key came from: "FILE:LINE:COL" or "--set crowd.…=…", for messages.

  /// "crowd.<element>.<id>.<attribute>".
  [[nodiscard]] std::string key() const;
};

/// What one crowd key changed in one element of one file (summary.json's `crowd_overrides`).
struct CrowdChange {
  std::string key;                      ///< "crowd.personFlow.premium.number".
  std::string value;                    ///< The new attribute text.
  std::string file;                     ///< The file as the .sumocfg lists it, e.g. "parade.rou.xml".
  std::string written;                  ///< The file written, relative to the output folder: "crowd/parade.rou.xml".
  std::optional<std::string> previous;  ///< The attribute's text before; nullopt when it was added.

  friend bool operator==(const CrowdChange&, const CrowdChange&) = default;
};

/// One file of a .sumocfg's `route-files` or `additional-files`.
struct SumoInputFile {
  std::string option;           ///< "route-files" or "additional-files".
  std::string listed;           ///< The name as the .sumocfg lists it.
  std::filesystem::path path;   ///< Absolute and normalized (relative names against the .sumocfg's folder).
};

/// The route files, then the additional files, of `sumocfg` (an absolute path), each list in its order.
/// Throws CrowdOverrideError naming the .sumocfg when it cannot be read or parsed.
[[nodiscard]] std::vector<SumoInputFile> sumo_input_files(const std::filesystem::path& sumocfg);

/// Whether `args` (SUMO command-line arguments) set the route or additional files themselves
/// (`-r`, `--route-files`, `-a`, `--additional-files`, also as `--opt=value`); returns the argument.
[[nodiscard]] std::optional<std::string> sets_input_files(const std::vector<std::string>& args);

/// The input files of a .sumocfg in memory, and the crowd keys applied to them.
class CrowdDocuments {
 public:
  /// Reads and parses every file (plain, or .gz through zlib). Throws CrowdOverrideError naming the
  /// file (and `sumocfg`, which lists it) when one is missing, unreadable or not well-formed XML.
  CrowdDocuments(const std::filesystem::path& sumocfg, std::vector<SumoInputFile> files);
  ~CrowdDocuments();
  CrowdDocuments(CrowdDocuments&&) noexcept;
  CrowdDocuments& operator=(CrowdDocuments&&) noexcept;

  /// Applies `overrides` in order and returns every change, in the order of the keys, then of the
  /// files, then of the documents. Throws CrowdOverrideError (see the rules above) at the first key
  /// that does not apply; documents may then be partly changed.
  std::vector<CrowdChange> apply(const std::vector<CrowdOverride>& overrides);

  [[nodiscard]] const std::vector<SumoInputFile>& files() const;
  /// Whether apply() changed file `index` of files().
  [[nodiscard]] bool changed(std::size_t index) const;
  /// Where file `index` is written, relative to the output folder ("crowd/NAME", NAME the file's name
  /// without ".gz"; a name two changed files share gets "2-", "3-", … in front for the later ones).
  [[nodiscard]] std::string written_name(std::size_t index) const;
  /// The text file `index` is written as (what write_crowd_files writes).
  [[nodiscard]] std::string text(std::size_t index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes every changed document to `out_dir`/crowd/, and their names to its manifest (crowd_manifest),
/// after removing the files an earlier run wrote there (remove_crowd_files; nothing else in crowd/ is
/// touched), and returns the SUMO arguments that load the new lists: `--route-files` and/or
/// `--additional-files` with the list's every file, the changed ones at their written path and the
/// others at their original absolute path. Nothing changed: writes nothing and returns {}.
/// Throws CrowdOverrideError naming the file that cannot be written.
[[nodiscard]] std::vector<std::string> write_crowd_files(const CrowdDocuments& documents, const std::filesystem::path& out_dir);

/// Removes the files `out_dir`/crowd/'s manifest lists (an earlier run's, by name, only inside crowd/),
/// the manifest, and crowd/ itself if that leaves it empty; files the manifest does not list (the
/// user's own) stay. No manifest: nothing is removed. Throws CrowdOverrideError when a listed file
/// cannot be removed.
void remove_crowd_files(const std::filesystem::path& out_dir);

/// Load time: reads the files of `sumocfg` and applies `overrides` in memory, writing nothing; returns
/// the changes. Throws CrowdOverrideError.
[[nodiscard]] std::vector<CrowdChange> plan_crowd_overrides(const std::filesystem::path& sumocfg,
                                                            const std::vector<CrowdOverride>& overrides);

/// Run time: reads and applies again, checks that the changes are still `planned` (the files did not
/// change since the scenario loaded), writes the changed files (write_crowd_files) and returns the SUMO
/// arguments that load them. Throws CrowdOverrideError.
[[nodiscard]] std::vector<std::string> prepare_crowd_files(const std::filesystem::path& sumocfg,
                                                           const std::vector<CrowdOverride>& overrides,
                                                           const std::vector<CrowdChange>& planned,
                                                           const std::filesystem::path& out_dir);

}  // namespace cosim
