/// @file libtraci_source.cpp
/// A live view: PersonSource over libtraci, attached to a sumo-gui process (sumo_gui_process.h), and the
/// LiveView that draws the swarm in it. What SUMO is asked for persons is sumo_coupling.inc, compiled here
/// against namespace `libtraci` (and in libsumo_source.cpp against `libsumo`); this file adds connecting
/// to sumo-gui and drawing the swarm, which no other translation unit compiles.
///
/// Things sumo-gui and libtraci 1.15 do that shape this file (/work/shared/notes/libsumo-1.15-facts.md,
/// and checked here under Xvfb):
/// - libsumo's own GUI mode is experimental in 1.15 (cannot start twice, exits the process without a
///   display), so sumo-gui runs as its own process with `--remote-port` and libtraci attaches to it.
/// - Without `--start` sumo-gui waits for a click; without `--quit-on-end` its window stays after close().
/// - A missing or dying server kills a libtraci client with SIGPIPE (exit 141) unless SIGPIPE is
///   ignored; libtraci's own retries print to stdout and wait 1 s each. So SIGPIPE is ignored and the
///   connection is retried here, 0 retries per init(), checking all the while that sumo-gui still runs.
/// - With no display sumo-gui exits at once ("FXApp::openDisplay: unable to open display"). DISPLAY is
///   checked, and its X server asked for a greeting, before anything starts.
/// - sumo-gui answers a configuration it cannot load with a dialog and waits, silently (nothing on
///   stdout, stderr or its error log): so the configuration is first loaded once in libsumo, which
///   gives the same error messages as a run without --gui.
/// - POI width/height are ignored without an image: marker size comes from the view settings file
///   (view_settings). A filled polygon on a high layer hides roads and persons: coverage is filled
///   at layer -1 and outlined above; outlines repeat their first point.
/// - GUI::screenshot is written after the next step; the first call after a step waits for its frame;
///   a boundary set while sumo-gui draws is now and then lost (checked here, and retried).

#include "cosim/live_view.h"
#include "cosim/person_source.h"
#include "sumo/sumo_common.h"
#include "sumo/sumo_gui_process.h"

#include <libsumo/libtraci.h>

namespace cosim {
namespace {
namespace sumo_api = ::libtraci;
}  // namespace
}  // namespace cosim
#include "sumo/sumo_coupling.inc"

#include <fmt/format.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>
#include <thread>

namespace cosim {
namespace {

namespace fs = std::filesystem;
using detail::describe_status;
using detail::free_port;
using detail::GuiProcess;
using detail::kDisplayHint;
using detail::require_display;
using detail::tail_of;

/// True while a TraciSource exists in this process (it uses libtraci's one default connection).
std::atomic<bool> g_traci_open{false};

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

/// The view settings sumo-gui loads (`-g`): a white background; UAV markers a constant size on screen
/// whatever the zoom, labelled with their id; persons a constant size too.
std::string view_settings(double delay_ms) {
  std::string xml = "<viewsettings>\n";
  xml += "    <scheme name=\"uavcosim\">\n";
  xml += "        <background backgroundColor=\"white\" showGrid=\"0\"/>\n";
  xml += "        <persons person_minSize=\"1.00\" person_exaggeration=\"1.00\" person_constantSize=\"1\"/>\n";
  xml += "        <pois poi_minSize=\"0.00\" poi_exaggeration=\"1.20\" poi_constantSize=\"1\" poiDetail=\"24\"";
  xml += " poiName_show=\"1\" poiName_size=\"40.00\" poiName_color=\"0,0,0\" poiName_bgColor=\"0,0,0,0\"";
  xml += " poiName_constantSize=\"1\" poiType_show=\"0\"/>\n";
  xml += "        <polys poly_minSize=\"0.00\" poly_exaggeration=\"1.00\" poly_constantSize=\"0\"";
  xml += " polyName_show=\"0\" polyType_show=\"0\"/>\n";
  xml += "    </scheme>\n";
  xml += fmt::format("    <delay value=\"{}\"/>\n", delay_ms);
  xml += "</viewsettings>\n";
  return xml;
}

// The libtraci source that is also the live view: sumo-gui draws the swarm over its persons.
class TraciSource final : public SumoCoupling, public LiveView {
 public:
  TraciSource() : SumoCoupling(Reading::subscriptions) {
    if (g_traci_open.exchange(true)) {
      throw std::logic_error("open_sumo_gui: a sumo-gui connection is already open in this process");
    }
  }
  ~TraciSource() override {
    if (connected_) close_quietly();
    process_.reset();  // waits for sumo-gui to quit
    std::error_code ec;
    if (!folder_.empty()) fs::remove_all(folder_, ec);
    g_traci_open.store(false);
  }
  TraciSource(const TraciSource&) = delete;
  TraciSource& operator=(const TraciSource&) = delete;

  void start(const SumoLaunch& launch, const GuiOptions& gui) {
    enable_view(gui);
    // A folder of our own for the view settings and sumo-gui's output, removed with this object.
    std::string pattern = (fs::temp_directory_path() / "uavcosim-gui-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw SumoError(fmt::format("cannot create a folder in {}: {}", fs::temp_directory_path().string(), std::strerror(errno)));
    folder_ = pattern;
    log_ = folder_ / "sumo-gui.log";

    std::vector<std::string> args = detail::sumo_arguments(launch);
    const int port = free_port();
    args.insert(args.end(), {"--start", "--quit-on-end", "--remote-port", std::to_string(port), "--delay",
                             fmt::format("{}", gui.delay_ms)});
    if (!detail::sets_option(launch.extra_args, "window-size")) args.insert(args.end(), {"--window-size", "1280,900"});
    // A view settings file of the user's (extra_args) wins over ours.
    const bool own_settings = detail::sets_option(launch.extra_args, "gui-settings-file") ||
                              std::find(launch.extra_args.begin(), launch.extra_args.end(), "-g") != launch.extra_args.end();
    if (!own_settings) {
      const fs::path settings = folder_ / "view.xml";
      std::ofstream(settings) << view_settings(gui.delay_ms);
      args.insert(args.end(), {"-g", settings.string()});
    }
    process_ = std::make_unique<GuiProcess>(gui.program, args, log_);
    connect(port, gui);
    loaded();
  }

  [[nodiscard]] LiveView* live_view() override { return this; }

  /// Reads the persons as every SUMO source does, and keeps their bounding box: the screenshot is
  /// framed on the crowd and the UAVs.
  void read_persons(std::vector<std::string>& ids, Eigen::Matrix2Xd& positions_m) override {
    SumoCoupling::read_persons(ids, positions_m);
    if (positions_m.cols() > 0) {
      crowd_min_m_ = positions_m.rowwise().minCoeff();
      crowd_max_m_ = positions_m.rowwise().maxCoeff();
      crowd_seen_ = true;
    }
  }

  [[nodiscard]] ViewRequest view_request() const override { return {true, gui_.links}; }

  /// Draws `view`, at most every kMinDrawInterval of wall time (sumo-gui may step 100 times a second;
  /// each call to it costs a round trip that waits for its drawing): views in between are dropped.
  void show(const SwarmView& view) override {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ < kMinDrawInterval) return;
    last_draw_ = now;
    call("drawing the swarm", [&] { draw(view); });
  }

  void finish_view(const SwarmView& view) override {
    try {
      last_draw_ = {};  // the last view is always drawn
      show(view);
      if (!gui_.screenshot.empty()) save_screenshot(view);
    } catch (const std::exception& e) {
      // The run is over and its outputs are whole: a view that fails now costs only the screenshot.
      if (!gui_.screenshot.empty()) record_.screenshot_error = e.what();
    }
  }

  [[nodiscard]] ViewRecord view_record() const override { return record_; }

 protected:
  [[nodiscard]] std::string failure_context() const override {
    if (!process_) return {};
    // The socket closes a moment before the process can be reaped: give it half a second.
    const std::optional<int> status = process_->wait_exit(500);
    if (!status) return {};  // SUMO's own message says it all
    std::string text = fmt::format("; {} (pid {}) {}{}", program(), process_->pid(), describe_status(*status),
                                   WIFEXITED(*status) && WEXITSTATUS(*status) == 0 ? " (was its window closed?)" : "");
    const std::string output = tail_of(log_, 5);
    if (!output.empty()) text += fmt::format(", its last output:\n{}", output);
    return text;
  }

 private:
  [[nodiscard]] const std::string& program() const { return program_; }

  void connect(int port, const GuiOptions& gui) {
    program_ = gui.program;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(gui.startup_timeout_s);
    for (;;) {
      if (const std::optional<int> status = process_->wait_exit(0)) {
        const std::string output = tail_of(log_, 8);
        const bool display = output.find("display") != std::string::npos;
        throw SumoError(fmt::format("{} {} before it accepted the connection{}{}{}", gui.program, describe_status(*status),
                                    output.empty() ? "" : ":\n", output,
                                    display ? fmt::format("\n{}", kDisplayHint) : std::string()));
      }
      try {
        // 0 retries: libtraci's own retries print to stdout and sleep a second each.
        sumo_api::Simulation::init(port, 0, "localhost");
        connected_ = true;
        return;
      } catch (const std::exception&) {  // not listening yet
      }
      if (std::chrono::steady_clock::now() > deadline) {
        process_->stop();
        throw SumoError(fmt::format("{} did not accept a connection on port {} within {:g} s", gui.program, port,
                                    gui.startup_timeout_s));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  /// Makes this source a live view that draws the swarm (show) as `gui` asks.
  void enable_view(const GuiOptions& gui) {
    gui_ = gui;
    record_.program = gui.program;
    record_.delay_ms = gui.delay_ms;
    record_.links = gui.links;
    record_.screenshot = gui.screenshot.string();
  }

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

  fs::path folder_, log_;
  std::unique_ptr<GuiProcess> process_;
  std::string program_;
  bool connected_ = false;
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

void check_sumo_gui(const GuiOptions& gui) {
  // Negated so that NaN fails too.
  if (!(gui.delay_ms >= 0.0 && gui.delay_ms <= 1e7))
    throw std::invalid_argument(fmt::format("the GUI delay must be in [0, 1e7] ms, got {}", gui.delay_ms));
  if (!(gui.startup_timeout_s > 0.0)) throw std::invalid_argument("the GUI startup timeout must be > 0 s");
  if (!gui.screenshot.empty()) {
    if (gui.screenshot.filename().empty() || !gui.screenshot.has_extension())
      throw std::invalid_argument(
          fmt::format("--screenshot {}: give a file name with an image extension (.png)", gui.screenshot.string()));
    // Compared without a trailing separator: `--out out/live/` names the folder of out/live/view.png.
    auto normal = [](const fs::path& p) {
      fs::path n = fs::absolute(p).lexically_normal();
      return n.has_filename() ? n : n.parent_path();
    };
    const fs::path folder = normal(fs::absolute(gui.screenshot).parent_path());
    const bool out_folder = !gui.out_dir.empty() && folder == normal(gui.out_dir);
    std::error_code ec;
    if (!out_folder && !fs::is_directory(folder, ec))
      throw std::invalid_argument(fmt::format("--screenshot {}: the folder {} does not exist (give the --out folder "
                                              "or an existing one)", gui.screenshot.string(), folder.string()));
  }
  require_display();
}

std::unique_ptr<PersonSource> open_sumo_gui(const SumoLaunch& launch, const GuiOptions& gui) {
  check_sumo_gui(gui);
  detail::check_launch(launch);

  // Ignored for the rest of the process: libtraci writes to a socket sumo-gui may have closed.
  std::signal(SIGPIPE, SIG_IGN);
  // sumo-gui answers a refused configuration with a dialog and waits: have libsumo refuse it first.
  (void)open_libsumo(launch);

  GuiOptions options = gui;
  if (const char* program = std::getenv("UAVCOSIM_SUMO_GUI"); program != nullptr && *program != '\0') options.program = program;
  auto source = std::make_unique<TraciSource>();
  source->start(launch, options);
  return source;
}

}  // namespace cosim
