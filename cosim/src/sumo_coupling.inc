// -*- C++ -*-
/// @file sumo_coupling.inc
/// The SUMO side of the co-simulation, written once against `sumo_api::` and compiled twice:
/// libsumo_source.cpp includes it after `<libsumo/libsumo.h>` with `namespace sumo_api = ::libsumo;`,
/// libtraci_source.cpp after `<libsumo/libtraci.h>` with `namespace sumo_api = ::libtraci;`. (One
/// translation unit cannot include both libraries: they share their headers and differ only in the
/// namespace.) Each includer puts it in its own anonymous namespace inside `cosim`, so the two compiled
/// `SumoCoupling` classes are distinct, and derives from it only how SUMO is started and stopped.
///
/// Everything else SUMO is asked is here: stepping, reading persons and their vTypes, and drawing the
/// swarm in a live view (POIs and polygons; GUI calls for framing and the screenshot). Things SUMO 1.15
/// does that shape it (/work/shared/notes/libsumo-1.15-facts.md):
/// - Calls before load / after close throw SUMO's `ProcessError`, whose header is not installed, and
///   libtraci throws `tcpip::SocketException` when sumo-gui is gone: every call catches std::exception and
///   rethrows SumoError, with what the derived class knows of the cause (failure_context()).
/// - Reading persons: in libsumo plain getters beat subscriptions (0.06 ms at 600 walkers); over TraCI a
///   getter is a ~33 µs round trip per person, and per-person VAR_POSITION subscriptions (their results
///   come with the step's answer) are 20x cheaper. Both ways give the same values in SUMO's order.
/// - POI width/height are ignored without an image: marker size comes from the view settings file
///   (libtraci_source.cpp). A filled polygon on a high layer hides roads and persons: coverage is filled
///   at layer -1 and outlined above; outlines repeat their first point.
/// - GUI::screenshot is written after the next step; the first call after a step waits for its frame;
///   a boundary set while sumo-gui draws is now and then lost (checked here, and retried).
///
/// Include it at file scope, after the library's header and after declaring the alias in the anonymous
/// namespace it fills:
///
///     #include <libsumo/libtraci.h>
///     namespace cosim { namespace { namespace sumo_api = ::libtraci; } }
///     #include "sumo_coupling.inc"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cosim/person_source.h"
#include "sumo_common.h"

namespace cosim {
namespace {

/// The channel colours of UAV markers and their coverage, by channel (cycling beyond eight): the
/// Okabe–Ito palette without its yellow and black (SUMO's persons and roads), plus purple and brown.
constexpr std::array<std::array<int, 3>, 8> kChannelColours{{{0, 114, 178},
                                                              {213, 94, 0},
                                                              {0, 158, 115},
                                                              {204, 121, 167},
                                                              {230, 159, 0},
                                                              {86, 180, 233},
                                                              {148, 103, 189},
                                                              {140, 86, 75}}};
/// Failed UAVs: a grey no sidewalk or road of SUMO's default scheme uses.
constexpr std::array<int, 3> kFailedColour{170, 170, 170};

class SumoCoupling : public PersonSource {
 protected:
  /// Appended to a failed call's message: what the derived class knows of the cause (e.g. that
  /// sumo-gui has exited). Empty by default.
  [[nodiscard]] virtual std::string failure_context() const { return {}; }

  /// Runs one SUMO call, turning any exception (TraCIException, SUMO's uninstalled ProcessError, a
  /// socket error) into SumoError.
  template <class Call>
  decltype(auto) call(const char* what, Call&& sumo_call) const {
    try {
      return std::forward<Call>(sumo_call)();
    } catch (const std::exception& e) {
      throw SumoError(fmt::format("SUMO {} failed: {}{}", what, e.what(), failure_context()));
    }
  }

 public:
  /// How read_persons() reads positions (see the file comment).
  enum class Reading { getters, subscriptions };

  void step() override {
    call("step", [] { sumo_api::Simulation::step(); });
  }
  [[nodiscard]] double time_s() const override {
    return call("getTime", [] { return sumo_api::Simulation::getTime(); });
  }
  [[nodiscard]] double step_length_s() const override { return step_length_s_; }
  [[nodiscard]] int expected_remaining() const override {
    return call("getMinExpectedNumber", [] { return sumo_api::Simulation::getMinExpectedNumber(); });
  }

  void read_persons(std::vector<std::string>& ids, Eigen::Matrix2Xd& positions_m) override {
    call("reading persons", [&] {
      ids = sumo_api::Person::getIDList();
      const auto n = static_cast<Eigen::Index>(ids.size());
      if (positions_m.cols() != n) positions_m.resize(2, n);  // Keeps the buffer while the count holds.
      if (reading_ == Reading::getters) {
        for (Eigen::Index i = 0; i < n; ++i) {
          // z is INVALID_DOUBLE_VALUE on 2-D networks; the swarm's users stand on the ground anyway.
          const libsumo::TraCIPosition p = sumo_api::Person::getPosition(ids[static_cast<std::size_t>(i)]);
          positions_m(0, i) = p.x;
          positions_m(1, i) = p.y;
        }
      } else {
        read_subscribed(ids, positions_m);
      }
      if (drawing_ && n > 0) {
        crowd_min_m_ = positions_m.rowwise().minCoeff();
        crowd_max_m_ = positions_m.rowwise().maxCoeff();
        crowd_seen_ = true;
      }
    });
  }

  [[nodiscard]] std::string type_of(const std::string& person_id) override {
    return call("Person.getTypeID", [&] { return sumo_api::Person::getTypeID(person_id); });
  }

  [[nodiscard]] std::optional<std::string> type_parameter(const std::string& type_id,
                                                          const std::string& key) override {
    std::string value =
        call("VehicleType.getParameter", [&] { return sumo_api::VehicleType::getParameter(type_id, key); });
    // SUMO answers "" for a missing key, so an explicitly empty value counts as missing too.
    if (value.empty()) return std::nullopt;
    return value;
  }

  [[nodiscard]] std::string version() const override {
    return call("getVersion", [] { return sumo_api::Simulation::getVersion().second; });
  }

  [[nodiscard]] ViewRequest view_request() const override {
    if (!drawing_) return {};
    return {true, gui_.links};
  }

  /// Draws `view`, at most every kMinDrawInterval of wall time (sumo-gui may step 100 times a second;
  /// each call to it costs a round trip that waits for its drawing): views in between are dropped.
  void show(const SwarmView& view) override {
    if (!drawing_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ < kMinDrawInterval) return;
    last_draw_ = now;
    call("drawing the swarm", [&] { draw(view); });
  }

  void finish_view(const SwarmView& view) override {
    if (!drawing_) return;
    try {
      last_draw_ = {};  // the last view is always drawn
      show(view);
      if (!gui_.screenshot.empty()) save_screenshot(view);
    } catch (const std::exception& e) {
      // The run is over and its outputs are whole: a view that fails now costs only the screenshot.
      if (!gui_.screenshot.empty()) record_.screenshot_error = e.what();
    }
  }

  [[nodiscard]] std::optional<ViewRecord> view_record() const override {
    if (!drawing_) return std::nullopt;
    return record_;
  }

 protected:
  explicit SumoCoupling(Reading reading) : reading_(reading) {}

  /// Makes this source a live view that draws the swarm (show) as `gui` asks.
  void enable_view(const GuiOptions& gui) {
    drawing_ = true;
    gui_ = gui;
    record_.program = gui.program;
    record_.delay_ms = gui.delay_ms;
    record_.links = gui.links;
    record_.screenshot = gui.screenshot.string();
  }

  /// Once SUMO has loaded: reads its step length.
  void loaded() {
    step_length_s_ = call("getDeltaT", [] { return sumo_api::Simulation::getDeltaT(); });
  }

  /// Closes the simulation, ignoring SUMO's complaints (closing an unloaded libsumo may throw; a dead
  /// sumo-gui's socket does).
  static void close_quietly() noexcept {
    try {
      sumo_api::Simulation::close();
    } catch (...) {  // NOLINT(bugprone-empty-catch): nothing to recover, the process is clean either way.
    }
  }

 private:
  /// Per UAV: what the view shows now, so that only changes are sent.
  struct Marker {
    double x = std::numeric_limits<double>::quiet_NaN();
    double y = std::numeric_limits<double>::quiet_NaN();
    int channel = -1;
    bool alive = true;
    bool circles = false;  // its coverage polygons are in the view
    double circle_x = 0.0;  // their centre
    double circle_y = 0.0;
  };

  void read_subscribed(const std::vector<std::string>& ids, Eigen::Matrix2Xd& positions_m) {
    // Results of earlier subscriptions arrived with the last step's answer; a person that is new
    // here is subscribed (its results come from the next step on) and read once by a getter.
    const libsumo::SubscriptionResults results = sumo_api::Person::getAllSubscriptionResults();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto col = static_cast<Eigen::Index>(i);
      const auto found = results.find(ids[i]);
      const libsumo::TraCIPosition* p = nullptr;
      if (found != results.end()) {
        const auto value = found->second.find(libsumo::VAR_POSITION);
        if (value != found->second.end()) p = dynamic_cast<const libsumo::TraCIPosition*>(value->second.get());
      }
      if (p != nullptr) {
        positions_m(0, col) = p->x;
        positions_m(1, col) = p->y;
      } else {
        sumo_api::Person::subscribe(ids[i], {libsumo::VAR_POSITION});
        const libsumo::TraCIPosition q = sumo_api::Person::getPosition(ids[i]);
        positions_m(0, col) = q.x;
        positions_m(1, col) = q.y;
      }
    }
  }

  static libsumo::TraCIColor channel_colour(int channel, int alpha) {
    const auto& c = kChannelColours[static_cast<std::size_t>(channel) % kChannelColours.size()];
    return {c[0], c[1], c[2], alpha};
  }

  /// A circle of radius `r` around (x, y), its first point repeated (SUMO draws outlines open).
  libsumo::TraCIPositionVector circle(double x, double y, double r) const {
    libsumo::TraCIPositionVector shape;
    shape.value.resize(unit_circle_.size());
    for (std::size_t k = 0; k < unit_circle_.size(); ++k) {
      shape.value[k].x = x + r * unit_circle_[k].first;
      shape.value[k].y = y + r * unit_circle_[k].second;
    }
    return shape;
  }

  static std::string uav_id(std::size_t k) { return fmt::format("uav.{}", k); }
  static std::string area_id(std::size_t k) { return fmt::format("uav.{}.coverage", k); }
  static std::string ring_id(std::size_t k) { return fmt::format("uav.{}.range", k); }
  static std::string link_id(std::size_t i) { return fmt::format("link.{}", i); }

  // Layers: coverage fill under the network (-1), outlines and links over it, markers on top.
  static constexpr int kAreaLayer = -1;
  static constexpr int kLinkLayer = 4;
  static constexpr int kRingLayer = 5;
  static constexpr int kMarkerLayer = 10;
  static constexpr int kAreaAlpha = 45;
  static constexpr int kRingAlpha = 190;  // below 255: only markers have the exact channel colour
  static constexpr int kLinkAlpha = 160;
  static constexpr int kCirclePoints = 32;  // a filled polygon costs sumo-gui's every frame by its points
  static constexpr std::chrono::milliseconds kMinDrawInterval{40};  // 25 views a second at most

  void draw(const SwarmView& view) {
    const auto m = static_cast<std::size_t>(view.uav_positions_m.cols());
    const bool coverage = view.coverage_radius_m > 0.0;
    if (markers_.size() != m) create_markers(view, m, coverage);
    for (std::size_t k = 0; k < m; ++k) {
      Marker& mark = markers_[k];
      const double x = view.uav_positions_m(0, static_cast<Eigen::Index>(k));
      const double y = view.uav_positions_m(1, static_cast<Eigen::Index>(k));
      const bool alive = view.alive[k] != 0;
      const int channel = view.channels[k];
      if (alive != mark.alive || channel != mark.channel) {
        sumo_api::POI::setColor(uav_id(k), alive ? channel_colour(channel, 255)
                                                 : libsumo::TraCIColor(kFailedColour[0], kFailedColour[1], kFailedColour[2]));
        sumo_api::POI::setType(uav_id(k), alive ? fmt::format("channel {}", channel) : std::string("failed"));
        if (coverage && mark.circles && !alive) {
          // A failed UAV covers nothing. Its circles go (a transparent fill would still hide the fills
          // drawn after it on the same layer).
          sumo_api::Polygon::remove(area_id(k), kAreaLayer);
          sumo_api::Polygon::remove(ring_id(k), kRingLayer);
          mark.circles = false;
        } else if (coverage && alive && mark.circles) {
          sumo_api::Polygon::setColor(area_id(k), channel_colour(channel, kAreaAlpha));
          sumo_api::Polygon::setColor(ring_id(k), channel_colour(channel, kRingAlpha));
        } else if (coverage && alive) {
          add_circles(k, x, y, channel, view.coverage_radius_m);
          mark.circles = true;
          mark.circle_x = x;
          mark.circle_y = y;
        }
        mark.alive = alive;
        mark.channel = channel;
      }
      if (x != mark.x || y != mark.y) {
        sumo_api::POI::setPosition(uav_id(k), x, y);
        mark.x = x;
        mark.y = y;
      }
      // Circles follow once their centre is off by 1 % of the radius (invisible at any zoom that shows
      // the circle): a moved filled polygon is the dearest thing to redraw.
      if (coverage && mark.circles && std::hypot(x - mark.circle_x, y - mark.circle_y) > 0.01 * view.coverage_radius_m) {
        const libsumo::TraCIPositionVector shape = circle(x, y, view.coverage_radius_m);
        sumo_api::Polygon::setShape(area_id(k), shape);
        sumo_api::Polygon::setShape(ring_id(k), shape);
        mark.circle_x = x;
        mark.circle_y = y;
      }
    }
    if (gui_.links) draw_links(view);
  }

  void create_markers(const SwarmView& view, std::size_t m, bool coverage) {
    unit_circle_.resize(kCirclePoints + 1);
    for (int k = 0; k <= kCirclePoints; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * (k % kCirclePoints) / kCirclePoints;
      unit_circle_[static_cast<std::size_t>(k)] = {std::cos(a), std::sin(a)};
    }
    markers_.assign(m, Marker{});
    for (std::size_t k = 0; k < m; ++k) {
      const double x = view.uav_positions_m(0, static_cast<Eigen::Index>(k));
      const double y = view.uav_positions_m(1, static_cast<Eigen::Index>(k));
      const int channel = view.channels[k];
      sumo_api::POI::add(uav_id(k), x, y, channel_colour(channel, 255), fmt::format("channel {}", channel), kMarkerLayer);
      if (coverage) add_circles(k, x, y, channel, view.coverage_radius_m);
      markers_[k] = {x, y, channel, true, coverage, x, y};
    }
  }

  void add_circles(std::size_t k, double x, double y, int channel, double radius_m) {
    const libsumo::TraCIPositionVector shape = circle(x, y, radius_m);
    sumo_api::Polygon::add(area_id(k), shape, channel_colour(channel, kAreaAlpha), true, "coverage", kAreaLayer);
    sumo_api::Polygon::add(ring_id(k), shape, channel_colour(channel, kRingAlpha), false, "range", kRingLayer, 1.5);
  }

  void draw_links(const SwarmView& view) {
    const auto n = static_cast<std::size_t>(view.link_users_m.cols());
    for (std::size_t i = 0; i < n; ++i) {
      const auto uav = static_cast<Eigen::Index>(view.link_uavs[i]);
      libsumo::TraCIPositionVector line;
      line.value.resize(2);
      line.value[0].x = view.uav_positions_m(0, uav);
      line.value[0].y = view.uav_positions_m(1, uav);
      line.value[1].x = view.link_users_m(0, static_cast<Eigen::Index>(i));
      line.value[1].y = view.link_users_m(1, static_cast<Eigen::Index>(i));
      const int channel = view.channels[static_cast<std::size_t>(uav)];
      if (i >= link_channels_.size()) {
        sumo_api::Polygon::add(link_id(i), line, channel_colour(channel, kLinkAlpha), false, "link", kLinkLayer, 0.5);
        link_channels_.push_back(channel);
        continue;
      }
      sumo_api::Polygon::setShape(link_id(i), line);
      if (link_channels_[i] != channel) {
        sumo_api::Polygon::setColor(link_id(i), channel_colour(channel, kLinkAlpha));
        link_channels_[i] = channel;
      }
    }
    while (link_channels_.size() > n) {  // links of users no longer served
      sumo_api::Polygon::remove(link_id(link_channels_.size() - 1));
      link_channels_.pop_back();
    }
  }

  /// A box in the network frame [m].
  struct Box {
    double xmin = 0.0, ymin = 0.0, xmax = 0.0, ymax = 0.0;
  };

  /// Frames the view on the crowd and the alive UAVs, then has sumo-gui save it under a `.partial` name
  /// (in the same folder, same extension: sumo-gui picks the format by it), renamed once complete.
  /// sumo-gui sometimes loses a boundary set while its view draws (its drawing saves and restores the
  /// viewport; the first frames may also still fit the view to the network), so the view's boundary is
  /// checked before the screenshot is asked for and after it is written, and all is tried again if it
  /// is not the one set.
  void save_screenshot(const SwarmView& view) {
    namespace fs = std::filesystem;
    const fs::path target = fs::absolute(gui_.screenshot);
    const fs::path partial = target.parent_path() / (target.stem().string() + ".partial" + target.extension().string());
    const std::optional<Box> box = framing(view);
    std::error_code ec;
    constexpr int kAttempts = 5;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      fs::remove(partial, ec);
      if (box) call("GUI.setBoundary", [&] { sumo_api::GUI::setBoundary(DEFAULT_VIEW, box->xmin, box->ymin, box->xmax, box->ymax); });
      // The first call after a step waits for its frame: one frame with the new boundary.
      step();
      (void)time_s();
      if (box && !shows(*box)) continue;
      call("GUI.screenshot", [&] { sumo_api::GUI::screenshot(DEFAULT_VIEW, partial.string()); });
      if (!wait_for_image(partial)) break;
      if (box && !shows(*box)) continue;
      fs::rename(partial, target, ec);
      if (ec) {
        fs::remove(partial, ec);
        record_.screenshot_error = fmt::format("cannot rename the screenshot to {}: {}", target.string(), ec.message());
        return;
      }
      record_.screenshot_written = true;
      return;
    }
    fs::remove(partial, ec);
    record_.screenshot_error =
        fmt::format("sumo-gui did not write the screenshot{} in {} attempts", box ? " of the framed view" : "", kAttempts);
  }

  /// Steps sumo-gui until `path` holds a whole image (it writes a screenshot after the step that follows
  /// its request); false after 40 steps without one.
  bool wait_for_image(const std::filesystem::path& path) {
    std::uintmax_t last_size = 0;
    for (int k = 0; k < 40; ++k) {
      step();
      (void)time_s();
      std::error_code ec;
      const std::uintmax_t size = std::filesystem::file_size(path, ec);
      if (!ec && size > 0 && size == last_size && detail::image_file_complete(path)) return true;
      last_size = ec ? 0 : size;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  /// Whether the view now shows `box` as setBoundary does: `box` centred and fitted in it (the view
  /// widens one side to its own aspect ratio).
  bool shows(const Box& box) const {
    const libsumo::TraCIPositionVector b = call("GUI.getBoundary", [] { return sumo_api::GUI::getBoundary(DEFAULT_VIEW); });
    if (b.value.size() != 2) return false;
    const double w = box.xmax - box.xmin, h = box.ymax - box.ymin;
    const double tol = 0.01 * std::max(w, h);
    const double gw = b.value[1].x - b.value[0].x, gh = b.value[1].y - b.value[0].y;
    const bool contains = b.value[0].x <= box.xmin + tol && b.value[0].y <= box.ymin + tol &&
                          b.value[1].x >= box.xmax - tol && b.value[1].y >= box.ymax - tol;
    return contains && (std::abs(gw - w) <= tol || std::abs(gh - h) <= tol);
  }

  /// The box around the crowd and the alive UAVs, with a margin; nullopt when there is neither.
  std::optional<Box> framing(const SwarmView& view) const {
    Box box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    auto include = [&](double x, double y) {
      box.xmin = std::min(box.xmin, x);
      box.ymin = std::min(box.ymin, y);
      box.xmax = std::max(box.xmax, x);
      box.ymax = std::max(box.ymax, y);
    };
    if (crowd_seen_) {
      include(crowd_min_m_.x(), crowd_min_m_.y());
      include(crowd_max_m_.x(), crowd_max_m_.y());
    }
    for (Eigen::Index k = 0; k < view.uav_positions_m.cols(); ++k)
      if (view.alive[static_cast<std::size_t>(k)] != 0) include(view.uav_positions_m(0, k), view.uav_positions_m(1, k));
    if (!(box.xmin <= box.xmax)) return std::nullopt;  // nothing to frame: keep sumo-gui's view of the network
    const double pad = std::max(20.0, 0.08 * std::max(box.xmax - box.xmin, box.ymax - box.ymin));
    return Box{box.xmin - pad, box.ymin - pad, box.xmax + pad, box.ymax + pad};
  }

  Reading reading_;
  double step_length_s_ = 0.0;
  bool drawing_ = false;
  GuiOptions gui_;
  ViewRecord record_;
  std::vector<Marker> markers_;
  std::vector<std::pair<double, double>> unit_circle_;
  std::vector<int> link_channels_;  // per link polygon in the view: its colour's channel
  std::chrono::steady_clock::time_point last_draw_{};
  Eigen::Vector2d crowd_min_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d crowd_max_m_ = Eigen::Vector2d::Zero();
  bool crowd_seen_ = false;
};

}  // namespace
}  // namespace cosim
