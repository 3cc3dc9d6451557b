/// @file static_source.cpp
/// Fixed users from a CSV file (static_source.h). Every check of the file happens in read_static_users,
/// which the scenario loader calls, so a bad file stops a run before any output exists.

#include "cosim/static_source.h"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>
#include <utility>

namespace cosim {
namespace {

constexpr std::string_view kBlanks = " \t";

std::string_view trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kBlanks) - first + 1);
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  while (true) {
    const std::size_t comma = line.find(',');
    cells.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return cells;
    line.remove_prefix(comma + 1);
  }
}

// A whole cell as a double: "1.5", "-3", "2e3" (a leading '+' allowed); nullopt for anything else.
std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

enum Column { person_id, user_class, x_m, y_m, target_mbps, column_count };
constexpr std::array<std::string_view, column_count> kColumnNames{"person_id", "class", "x_m", "y_m", "target_mbps"};
constexpr std::array<bool, column_count> kRequired{true, true, true, true, false};

const char* class_word(uav::UserClass user_class) {
  return user_class == uav::UserClass::premium ? "premium" : "regular";
}

}  // namespace

StaticUsers read_static_users(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw StaticUsersError(name + ": users file not found");
  if (!std::filesystem::is_regular_file(status)) throw StaticUsersError(name + ": users file is not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StaticUsersError(name + ": users file cannot be read");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw StaticUsersError(name + ": users file cannot be read");

  auto fail = [&name](int line, const std::string& what) -> StaticUsersError {
    return StaticUsersError(fmt::format("{}:{}: {}", name, line, what));
  };

  StaticUsers result;
  result.file = file;
  std::array<int, column_count> column_of{-1, -1, -1, -1, -1};  // column -> cell index in a row
  std::size_t cells_per_row = 0;
  bool have_header = false;
  int header_line = 0;
  std::unordered_map<std::string, int> line_of_id;  // person_id -> line that defined it

  std::string_view rest = text;
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // a UTF-8 byte order mark (spreadsheets write one)
  int line_number = 0;
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    if (content.find('"') != std::string_view::npos)
      throw fail(line_number, "quoted cells are not supported (a cell cannot hold '\"' or ',')");
    const std::vector<std::string_view> cells = split_cells(content);

    if (!have_header) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const std::string_view cell = cells[i];
        std::size_t c = 0;
        while (c < column_count && kColumnNames[c] != cell) ++c;
        if (cell.empty())
          throw fail(line_number, fmt::format("header cell {} is empty (columns: person_id, class, x_m, y_m and "
                                              "optionally target_mbps)", i + 1));
        if (c == column_count)
          throw fail(line_number, fmt::format("header names an unknown column '{}' (known: person_id, class, x_m, "
                                              "y_m, target_mbps)", cell));
        if (column_of[c] >= 0) throw fail(line_number, fmt::format("header names column '{}' twice", cell));
        column_of[c] = static_cast<int>(i);
      }
      std::string missing;
      for (std::size_t c = 0; c < column_count; ++c)
        if (kRequired[c] && column_of[c] < 0) missing += (missing.empty() ? "" : ", ") + std::string(kColumnNames[c]);
      if (!missing.empty())
        throw fail(line_number, "header lacks the column(s) " + missing +
                                    " (the first line that is not blank or a # comment is the header; required: "
                                    "person_id, class, x_m, y_m)");
      cells_per_row = cells.size();
      have_header = true;
      header_line = line_number;
      continue;
    }

    if (cells.size() != cells_per_row)
      throw fail(line_number, fmt::format("has {} cells, the header {}", cells.size(), cells_per_row));
    auto cell = [&](Column c) { return cells[static_cast<std::size_t>(column_of[c])]; };

    StaticUser user;
    user.line = line_number;
    user.person_id = std::string(cell(person_id));
    if (user.person_id.empty()) throw fail(line_number, "person_id is empty");
    if (const auto [it, fresh] = line_of_id.emplace(user.person_id, line_number); !fresh)
      throw fail(line_number, fmt::format("person_id '{}' repeats the one of line {}", user.person_id, it->second));

    const std::string_view class_text = cell(user_class);
    if (class_text == "premium") {
      user.user_class = uav::UserClass::premium;
    } else if (class_text == "regular") {
      user.user_class = uav::UserClass::regular;
    } else {
      throw fail(line_number, fmt::format("class '{}' of '{}' is neither premium nor regular", class_text, user.person_id));
    }

    for (const Column c : {x_m, y_m}) {
      const std::optional<double> value = parse_number(cell(c));
      if (!value || !std::isfinite(*value))
        throw fail(line_number, fmt::format("{} '{}' of '{}' is not a finite number [m]", kColumnNames[c], cell(c),
                                            user.person_id));
      (c == x_m ? user.x_m : user.y_m) = *value;
    }

    if (column_of[target_mbps] >= 0 && !cell(target_mbps).empty()) {
      const std::optional<double> value = parse_number(cell(target_mbps));
      if (!value || !std::isfinite(*value) || *value <= 0.0)
        throw fail(line_number, fmt::format("target_mbps '{}' of '{}' is not a number > 0 [Mbps] (leave the cell "
                                            "empty for the scenario's [qos] class target)",
                                            cell(target_mbps), user.person_id));
      user.target_mbps = *value;
    }
    result.users.push_back(std::move(user));
  }

  if (!have_header)
    throw StaticUsersError(name + ": users file has no header line and no users (it needs a header "
                                  "person_id,class,x_m,y_m[,target_mbps] and one row per user)");
  if (result.users.empty())
    throw StaticUsersError(fmt::format("{}:{}: users file has a header but no users after it", name, header_line));
  return result;
}

StaticPersonSource::StaticPersonSource(StaticUsers users, double step_length_s)
    : file_(std::move(users.file)), step_length_s_(step_length_s) {
  // Negated so that NaN fails too.
  if (!(step_length_s > 0.0 && step_length_s <= 10.0))
    throw std::invalid_argument(fmt::format("StaticPersonSource: step length must be in (0, 10] s, got {}", step_length_s));
  const double step_ms = step_length_s * 1000.0;
  if (std::abs(step_ms - std::round(step_ms)) > 1e-6)
    throw std::invalid_argument(fmt::format(
        "StaticPersonSource: step length must be a whole number of milliseconds (as SUMO's), got {} s", step_length_s));
  step_ms_ = std::lround(step_ms);
  if (users.users.empty()) throw std::invalid_argument("StaticPersonSource: " + file_.string() + " holds no users");

  const auto n = static_cast<Eigen::Index>(users.users.size());
  positions_m_.resize(2, n);
  ids_.reserve(users.users.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    StaticUser& user = users.users[static_cast<std::size_t>(i)];
    positions_m_(0, i) = user.x_m;
    positions_m_(1, i) = user.y_m;
    // One synthetic vType per distinct (class, target): "premium", "regular@42.5".
    std::string type = class_word(user.user_class);
    if (user.target_mbps) type += fmt::format("@{}", *user.target_mbps);
    types_.try_emplace(type, Type{user.user_class, user.target_mbps});
    if (!type_of_person_.emplace(user.person_id, type).second)
      throw std::invalid_argument(fmt::format("StaticPersonSource: person_id '{}' repeats", user.person_id));
    ids_.push_back(std::move(user.person_id));
  }
}

void StaticPersonSource::step() { ++steps_; }

double StaticPersonSource::time_s() const {
  // SUMO's clock: integer milliseconds divided by 1000, so 150 steps of 0.1 s are exactly 15.0 s.
  return static_cast<double>(steps_ * step_ms_) / 1000.0;
}

int StaticPersonSource::expected_remaining() const { return static_cast<int>(ids_.size()); }

void StaticPersonSource::read_persons(std::vector<std::string>& ids, Eigen::Matrix2Xd& positions_m) {
  ids = ids_;  // Assignment reuses the caller's buffers once they are large enough.
  positions_m = positions_m_;
}

std::string StaticPersonSource::type_of(const std::string& person_id) {
  const auto it = type_of_person_.find(person_id);
  if (it == type_of_person_.end())
    throw std::out_of_range("StaticPersonSource: no user '" + person_id + "' in " + file_.string());
  return it->second;
}

std::optional<std::string> StaticPersonSource::type_parameter(const std::string& type_id, const std::string& key) {
  const auto it = types_.find(type_id);
  if (it == types_.end()) return std::nullopt;
  if (key == "qos.class") return std::string(class_word(it->second.user_class));
  // Shortest text that round-trips: the Crowd parses back exactly the file's value.
  if (key == "qos.target_mbps" && it->second.target_mbps) return fmt::format("{}", *it->second.target_mbps);
  return std::nullopt;
}

std::string StaticPersonSource::version() const {
  return fmt::format("static users ({}, {} users)", file_.string(), ids_.size());
}

}  // namespace cosim
