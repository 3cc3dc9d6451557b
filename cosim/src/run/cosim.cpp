#include "cosim/cosim.h"

#include "cosim/build_id.h"
#include "cosim/static_source.h"
#include "run/run_statistics.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

namespace cosim {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using detail::class_json;
using detail::finite_or_null;
using detail::RecoveryTracker;
using detail::WindowStats;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

json target_json(const uav::TargetReach& t) {
  return {{"target_mbps", t.target_mbps},
          {"feasible", t.feasible},
          {"max_horizontal_m", t.max_horizontal_m},
          {"limited_by_range", t.limited_by_range}};
}

}  // namespace

std::unique_ptr<PersonSource> open_person_source(const Scenario& scenario, const std::filesystem::path& out_dir,
                                                 const std::optional<GuiOptions>& gui) {
  auto open_sumo = [&](const SumoLaunch& launch) { return gui ? open_sumo_gui(launch, *gui) : open_libsumo(launch); };
  if (gui && scenario.users.kind == UserSource::Kind::static_file)
    throw std::invalid_argument("--gui shows the run in sumo-gui, but this scenario's users are fixed ([users] source = \"static\", " +
                                scenario.users.file.string() + "): no SUMO runs to show them. Run it without --gui");
  if (gui) check_sumo_gui(*gui);  // before anything is written
  switch (scenario.users.kind) {
    case UserSource::Kind::sumo: {
      if (scenario.crowd.empty()) return open_sumo(scenario.sumo);
      std::error_code ec;
      std::filesystem::create_directories(out_dir, ec);
      if (ec) throw std::runtime_error("cannot create output folder " + out_dir.string() + ": " + ec.message());
      remove_stale_summary(out_dir);
      SumoLaunch launch = scenario.sumo;
      // SUMO's command line wins over the .sumocfg: the new lists replace the configuration's.
      const std::vector<std::string> args = prepare_crowd_files(scenario.sumo.config, scenario.crowd, scenario.crowd_changes, out_dir);
      launch.extra_args.insert(launch.extra_args.end(), args.begin(), args.end());
      return open_sumo(launch);
    }
    case UserSource::Kind::static_file:
      return std::make_unique<StaticPersonSource>(read_static_users(scenario.users.file), scenario.sumo.step_length_s);
  }
  throw std::logic_error("open_person_source: unknown [users] source");
}

json link_budget_report(const Scenario& scenario) {
  const uav::LinkBudget budget =
      uav::link_budget(scenario.swarm.radio, scenario.swarm.fleet.altitude_m, scenario.swarm.fleet.comm_range_m,
                       {scenario.qos.premium_target_mbps, scenario.qos.regular_target_mbps});
  return {{"best_snr_db", budget.best_snr_db},
          {"best_rate_mbps", budget.best_rate_mbps},
          {"range_horizontal_m", budget.range_horizontal_m},
          {"premium", target_json(budget.targets[0])},
          {"regular", target_json(budget.targets[1])}};
}

namespace {

// One SUMO step's crowd, handed from the SUMO thread to the swarm thread.
struct CrowdFrame {
  long step = 0;
  double time_s = 0.0;
  uav::Users users;
  std::vector<std::string> ids;  // filled only on steps that write users.csv rows
  bool joined = false;           // someone new: their targets join the feasibility check
};

// A queue between the two threads. close() wakes everyone; pop() then returns nullopt once empty.
template <class T>
class Channel {
 public:
  void push(T value) {
    std::lock_guard lock(mutex_);
    items_.push_back(std::move(value));
    ready_.notify_one();
  }
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    T value = std::move(items_.front());
    items_.pop_front();
    return value;
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<T> items_;
  bool closed_ = false;
};

// The newest SwarmView, from the swarm thread to the SUMO thread (which alone may call SUMO). One slot:
// a view not yet taken is replaced by the next. Buffers are swapped, never copied.
class ViewMailbox {
 public:
  // Leaves `view` holding an old buffer, to fill again.
  void publish(SwarmView& view) {
    std::lock_guard lock(mutex_);
    std::swap(slot_, view);
    fresh_ = true;
  }
  // Whether a view came since the last take; if so, `view` is it.
  bool take(SwarmView& view) {
    std::lock_guard lock(mutex_);
    if (!fresh_) return false;
    std::swap(slot_, view);
    fresh_ = false;
    return true;
  }

 private:
  std::mutex mutex_;
  SwarmView slot_;
  bool fresh_ = false;
};

// Everything the swarm thread owns: the swarm, the failure schedule, the recorder's rows and the
// run's accumulators. It sees the crowd only through frames.
class SwarmSide {
 public:
  // `views`: where to publish a SwarmView after each recorded step (a live view), or nullptr.
  SwarmSide(const Scenario& scenario, double begin_s, long users_every, RunRecorder& recorder,
            const ProgressCallback& progress, ViewMailbox* views, bool premium_links)
      : scenario_(scenario),
        begin_s_(begin_s),
        users_every_(users_every),
        recorder_(recorder),
        progress_(progress),
        swarm_(scenario.swarm, scenario.initial_state()),
        failures_(scenario.failures, scenario.uav_count, scenario.sumo.seed),
        views_(views),
        premium_links_(premium_links) {}

  void process(const CrowdFrame& frame) {
    const uav::Users& users = frame.users;
    const double now_s = frame.time_s;
    peak_users_ = std::max<long>(peak_users_, users.size());
    if (frame.joined)
      for (double target : users.target_rate_mbps) targets_seen_.insert(target);

    const std::vector<int> failed = failures_.fire_due(now_s - begin_s_, swarm_.state());
    if (!failed.empty()) {
      swarm_.fail(failed);
      failures_fired_.push_back({{"time_s", now_s}, {"uav_ids", failed}});
      recoveries_.emplace_back(now_s, last_qos_, recorded_any_);
    }

    const double substep_s = scenario_.sumo.step_length_s / scenario_.run.swarm_substeps;
    for (int sub = 0; sub < scenario_.run.swarm_substeps; ++sub) {
      swarm_.evaluate(users, now_s + sub * substep_s, now_s);
      if (!checked_reach_ && users.size() > 0) warn_if_out_of_reach(users, now_s);
      for (const uav::ChannelSwitch& cs : swarm_.last_switches())
        switches_.push_back({{"time_s", cs.time_s}, {"uav_id", cs.uav}, {"from", cs.from_channel}, {"to", cs.to_channel}});
      if (sub == 0) {
        record(frame);
        if (views_ != nullptr) publish_view(frame);
      }
      swarm_.advance(substep_s);
    }
    if (progress_)
      progress_({now_s - begin_s_, scenario_.run.duration_s, last_qos_, swarm_.state().alive_count(),
                 static_cast<int>(switches_.size())});
  }

  void finish(json& summary) const {
    // Targets from the route file (qos.target_mbps) are checked like the scenario's.
    const double best = uav::link_budget(scenario_.swarm.radio, scenario_.swarm.fleet.altitude_m,
                                         scenario_.swarm.fleet.comm_range_m, {})
                            .best_rate_mbps;
    json infeasible = json::array();
    for (double target : targets_seen_)
      if (target > best) infeasible.push_back(target);
    summary["peak_users"] = peak_users_;
    summary["final"] = {{"premium", class_json(last_qos_.premium)},
                        {"regular", class_json(last_qos_.regular)},
                        {"uavs_alive", swarm_.state().alive_count()}};
    summary["time_averaged"] = {{"premium", whole_.premium.to_json()}, {"regular", whole_.regular.to_json()}};
    summary["converged"] = {{"from_time_s", begin_s_ + converged_from_s()},
                            {"premium", converged_.premium.to_json()},
                            {"regular", converged_.regular.to_json()},
                            {"min_uav_separation_m", finite_or_null(converged_.min_separation_m)},
                            {"mean_min_uav_separation_m", finite_or_null(converged_.mean_min_separation_m())},
                            {"backhaul_connected_frac", converged_.backhaul_connected_frac()},
                            {"backhaul_feasible_frac", converged_.backhaul_feasible_frac()}};
    summary["min_uav_separation_m"] = finite_or_null(whole_.min_separation_m);
    summary["mean_min_uav_separation_m"] = finite_or_null(whole_.mean_min_separation_m());
    summary["backhaul_connected_frac"] = whole_.backhaul_connected_frac();
    summary["backhaul_feasible_frac"] = whole_.backhaul_feasible_frac();
    summary["mean_distance_flown_m"] = mean_distance_flown_m();
    summary["warnings"] = warnings_;
    summary["failures_fired"] = failures_fired_;
    json recovery = json::array();
    for (const RecoveryTracker& r : recoveries_) recovery.push_back(r.to_json());
    summary["recovery"] = recovery;
    summary["recovery_s"] = {{"premium", detail::worst_recovery_s(recoveries_, 0)},
                            {"regular", detail::worst_recovery_s(recoveries_, 1)}};
    summary["channel_switches"] = switches_;
    summary["blocked_channel_switches"] = swarm_.blocked_switches();
    summary["infeasible_targets_mbps"] = infeasible;
  }

  [[nodiscard]] const uav::StageTimes& stage_times() const { return swarm_.total_times(); }
  [[nodiscard]] double record_s() const { return record_s_; }

 private:
  // Rows of time t, written between evaluate() and advance(): rates of exactly these positions.
  void record(const CrowdFrame& frame) {
    const auto start = Clock::now();
    const uav::SwarmState& state = swarm_.state();
    last_qos_ = uav::summarize_qos(frame.users, swarm_.association(), swarm_.qos());
    const SwarmFigures figures{state.alive_count(), uav::min_alive_separation_m(state),
                               uav::backhaul_connected(state, scenario_.swarm.fleet.comm_range_m),
                               uav::backhaul_span_feasible(frame.users.positions_m, state.alive_count(),
                                                           scenario_.swarm.fleet)};
    whole_.add(last_qos_, figures);
    recorded_any_ = true;
    warn_if_nobody_served(frame.time_s);
    for (RecoveryTracker& r : recoveries_) r.add(frame.time_s, last_qos_);
    // 1e-9 s slack: frame times are sums of steps in floating point.
    if (frame.time_s - begin_s_ >= converged_from_s() - 1e-9) converged_.add(last_qos_, figures);
    if (last_positions_m_.cols() == state.positions_m.cols())
      distance_flown_m_ += (state.positions_m - last_positions_m_).colwise().norm().sum();
    last_positions_m_ = state.positions_m;
    recorder_.write_step(frame.time_s, last_qos_, figures, state, scenario_.swarm.fleet.altitude_m, swarm_.association());
    if (users_every_ > 0 && frame.step % users_every_ == 0)
      recorder_.write_users(frame.time_s, frame.users, frame.ids, state, swarm_.association(), swarm_.qos());
    record_s_ += seconds_since(start);
  }

  // A copy of what a live view draws of time t: the UAVs as recorded, and the served premium users.
  void publish_view(const CrowdFrame& frame) {
    const uav::SwarmState& state = swarm_.state();
    const double range_m = scenario_.swarm.fleet.comm_range_m;
    const double altitude_m = scenario_.swarm.fleet.altitude_m;
    view_.time_s = frame.time_s;
    view_.coverage_radius_m = range_m > altitude_m ? std::sqrt(range_m * range_m - altitude_m * altitude_m) : 0.0;
    view_.uav_positions_m = state.positions_m;
    view_.channels = state.channels;
    view_.alive = state.alive;
    view_.link_uavs.clear();
    link_users_.clear();
    if (premium_links_) {
      const std::vector<int>& serving = swarm_.association().serving_uav;
      for (std::size_t i = 0; i < serving.size(); ++i) {
        if (frame.users.classes[i] != uav::UserClass::premium || serving[i] < 0) continue;
        view_.link_uavs.push_back(serving[i]);
        link_users_.push_back(static_cast<Eigen::Index>(i));
      }
    }
    view_.link_users_m.resize(2, static_cast<Eigen::Index>(link_users_.size()));
    for (std::size_t k = 0; k < link_users_.size(); ++k)
      view_.link_users_m.col(static_cast<Eigen::Index>(k)) = frame.users.positions_m.col(link_users_[k]);
    views_->publish(view_);
  }

  // The converged window: the last run.converged_window_frac of the run.
  [[nodiscard]] double converged_from_s() const {
    return scenario_.run.duration_s * (1.0 - scenario_.run.converged_window_frac);
  }
  [[nodiscard]] double mean_distance_flown_m() const { return distance_flown_m_ / scenario_.uav_count; }

  // The paper's controller has no term for users out of range: a swarm that starts away from every user
  // may never find them. Said once, when the first users are there, with the way out.
  void warn_if_out_of_reach(const uav::Users& users, double now_s) {
    checked_reach_ = true;
    if (swarm_.association().unserved_out_of_range < users.size() || scenario_.swarm.qos.seek_speed_mps > 0.0 ||
        scenario_.swarm.control.mode != "qos")
      return;
    const std::string text = fmt::format(
        "at t = {:.1f} s no UAV is within range (uav.comm_range_m = {:g} m) of any of the {} users: the paper's "
        "controller has no term that draws a UAV toward users out of range, so the swarm may stay where it is. "
        "Start the swarm over the crowd ([uav] initial_box_m), or set [control] reading = \"robust\" (or "
        "seek_speed_mps > 0) to let idle UAVs seek unserved users",
        now_s, scenario_.swarm.fleet.comm_range_m, users.size());
    warnings_.push_back(text);
    fmt::print(stderr, "uavcosim: warning: {}\n", text);
  }

  // Whatever the controller, a run in which no UAV serves anyone for this long while users are there is
  // rarely what was meant (a swarm out of reach of the crowd, or one that cannot find it), and its
  // averages of 0 do not say why. warn_if_out_of_reach covers one controller at the first step only: a
  // robust swarm that seeks the crowd, too slowly to arrive, gave no word at all.
  static constexpr double nobody_served_warning_s = 30.0;

  // Says once, when nobody has been served for nobody_served_warning_s of simulated time in a row
  // while users were there (a step without users breaks the stretch: there was no one to serve).
  void warn_if_nobody_served(double now_s) {
    if (warned_nobody_served_) return;
    const int users = last_qos_.premium.users + last_qos_.regular.users;
    if (users == 0 || last_qos_.premium.served_frac > 0.0 || last_qos_.regular.served_frac > 0.0) {
      nobody_served_since_s_.reset();
      return;
    }
    if (!nobody_served_since_s_) nobody_served_since_s_ = now_s;
    // 1e-9 s slack: frame times are sums of steps in floating point.
    if (now_s - *nobody_served_since_s_ < nobody_served_warning_s - 1e-9) return;
    warned_nobody_served_ = true;
    const uav::ControlParams& control = scenario_.swarm.control;
    const std::string controller =
        control.mode == "qos" ? fmt::format("control.mode = \"qos\", reading = \"{}\"", uav::to_string(control.reading))
                              : fmt::format("control.mode = \"{}\"", control.mode);
    const std::string text = fmt::format(
        "no UAV served any user from t = {:.1f} s to t = {:.1f} s ({:g} s in a row, {} users at the end of it; {}): "
        "the swarm may be out of reach of the crowd (uav.comm_range_m = {:g} m) or unable to find it. Compare where "
        "it starts ([uav] initial_box_m, initial_positions_m) with where the users are (uavs.csv, users.csv)",
        *nobody_served_since_s_, now_s, nobody_served_warning_s, users, controller, scenario_.swarm.fleet.comm_range_m);
    warnings_.push_back(text);
    fmt::print(stderr, "uavcosim: warning: {}\n", text);
  }

  const Scenario& scenario_;
  double begin_s_;
  long users_every_;
  RunRecorder& recorder_;
  const ProgressCallback& progress_;
  uav::Swarm swarm_;
  uav::FailureSchedule failures_;
  WindowStats whole_, converged_;
  double distance_flown_m_ = 0.0;
  Eigen::Matrix2Xd last_positions_m_;
  bool checked_reach_ = false;
  std::optional<double> nobody_served_since_s_;  // the first step of the current stretch with nobody served [s]
  bool warned_nobody_served_ = false;
  json warnings_ = json::array();
  uav::QosMetrics last_qos_;
  json failures_fired_ = json::array();
  std::vector<RecoveryTracker> recoveries_;
  bool recorded_any_ = false;
  json switches_ = json::array();
  long peak_users_ = 0;
  std::set<double> targets_seen_;
  double record_s_ = 0.0;
  ViewMailbox* views_;
  bool premium_links_;
  SwarmView view_;                        // the buffer publish_view fills
  std::vector<Eigen::Index> link_users_;  // its served premium users
};

}  // namespace

namespace {

std::atomic<bool> g_sigint{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
extern "C" void on_sigint(int) { g_sigint.store(true); }
struct sigaction g_previous_sigint {};

}  // namespace

RunInterrupted::RunInterrupted(double time_s_, double duration_s_)
    : std::runtime_error(fmt::format("interrupted at t = {:.1f} s of {:g} s", time_s_, duration_s_)),
      time_s(time_s_),
      duration_s(duration_s_) {}

SigintStop::SigintStop() {
  g_sigint.store(false);
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: SUMO's and libtraci's system calls go on as if nothing came; SA_RESETHAND: a second
  // Ctrl-C ends the process at once, should a step hang.
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &action, &g_previous_sigint);
}

SigintStop::~SigintStop() { sigaction(SIGINT, &g_previous_sigint, nullptr); }

const std::atomic<bool>& SigintStop::requested() const { return g_sigint; }

json run_cosimulation(const Scenario& scenario, PersonSource& source, const std::filesystem::path& out_dir,
                      const ProgressCallback& progress, const std::atomic<bool>* stop) {
  const auto stopped = [stop] { return stop != nullptr && stop->load(); };
  const auto wall_start = Clock::now();
  RunRecorder recorder(out_dir);
  // Files an earlier run's crowd keys wrote: this run did not load them. Only those (by crowd/'s
  // manifest): the rest of crowd/ is the user's.
  if (scenario.crowd.empty()) remove_crowd_files(out_dir);
  json changes = json::array();
  for (const CrowdChange& c : scenario.crowd_changes)
    changes.push_back({{"key", c.key},
                       {"value", c.value},
                       {"file", c.file},
                       {"written", c.written},
                       {"previous", c.previous ? json(*c.previous) : json(nullptr)}});
  json summary = {{"build_id", current_build_id()},
                  {"config", scenario.resolved()},
                  {"crowd_overrides", changes},
                  {"scenario_file", scenario.file.string()},
                  {"sumo_version", source.version()},
                  {"seed", scenario.sumo.seed},
                  {"link_budget", link_budget_report(scenario)}};
  try {
    Crowd crowd(scenario.qos);
    crowd.set_anticipation(scenario.swarm.control.anticipation_s, scenario.swarm.control.anticipation_predictor);
    const double step_s = source.step_length_s();
    // Warm-up: SUMO alone, so a city that starts empty holds its crowd when the swarm starts.
    const long warmup_steps = std::lround(scenario.run.warmup_s / step_s);
    for (long step = 0; step < warmup_steps; ++step) {
      if (stopped()) throw RunInterrupted(0.0, scenario.run.duration_s);
      source.step();
    }
    const double begin_s = source.time_s();
    summary["swarm_start_time_s"] = begin_s;
    const long total_steps = std::lround(scenario.run.duration_s / step_s);
    const long users_every = std::lround(scenario.run.record_users_every_s / step_s);
    // The live view, if the source has one (--gui): it draws, the source only yields persons.
    LiveView* const live_view = source.live_view();
    // Without one, ViewRequest{} asks for nothing: no views are published, shown or finished.
    const ViewRequest view_request = live_view != nullptr ? live_view->view_request() : ViewRequest{};
    ViewMailbox views;
    SwarmView shown;  // the view last handed to the live view
    double gui_s = 0.0;
    SwarmSide swarm_side(scenario, begin_s, users_every, recorder, progress, view_request.swarm ? &views : nullptr,
                         view_request.premium_links);

    // SUMO never reads the swarm, so SUMO's step k+1 (on this thread: libsumo is used from one
    // thread only) runs while the swarm takes step k on a second thread. Frames keep their order,
    // so every output is what a sequential run writes. `frames` frames circulate: SUMO runs at most
    // frames − 1 steps ahead. Why 8: the two sides' costs per step vary at different times
    // (SUMO's while the crowd departs, the swarm's at a k-means re-plan or a burst of switches), and
    // a lead of a few steps lets each absorb the other's bursts instead of waiting (measured at city
    // scale, docs/performance.md: k-means 1.90 → 1.80 s, the paper reading 1.65 → 1.55 s; 16 frames
    // gave no more; a frame holds the crowd, ~1.4 MB at 20,000 walkers). With a live view, 3: the UAVs
    // drawn trail the persons drawn by the frames waiting. Without run.overlap_sumo the swarm takes
    // each frame here, in the sequential order, and no second thread starts: a sweep's runs then use
    // one core each.
    const bool overlap = scenario.run.overlap_sumo;
    const int frames = live_view != nullptr ? 3 : 8;
    Channel<CrowdFrame> full, empty;
    for (int i = 0; i < (overlap ? frames : 1); ++i) empty.push(CrowdFrame{});
    std::exception_ptr swarm_error;
    std::thread swarm_thread;
    if (overlap)
      swarm_thread = std::thread([&] {
        try {
          while (std::optional<CrowdFrame> frame = full.pop()) {
            swarm_side.process(*frame);
            empty.push(std::move(*frame));
          }
        } catch (...) {
          swarm_error = std::current_exception();
          empty.close();
        }
      });
    const auto stop_swarm_thread = [&] {
      full.close();
      if (swarm_thread.joinable()) swarm_thread.join();
    };
    double sumo_s = 0.0;
    double reached_s = 0.0;  // the swarm's time at the last step handed to it
    try {
      for (long step = 1; step <= total_steps; ++step) {
        if (stopped()) throw RunInterrupted(reached_s, scenario.run.duration_s);
        if (view_request.swarm && views.take(shown)) {
          const auto drawing = Clock::now();
          live_view->show(shown);
          gui_s += seconds_since(drawing);
        }
        const auto start = Clock::now();
        source.step();
        try {
          crowd.update(source);
        } catch (const SumoError&) {
          throw;
        } catch (const std::runtime_error& e) {
          // A bad vType param: name the configuration whose route files hold it (a users file is
          // checked when the scenario loads, so this names it only should a source fail here anyway).
          throw std::runtime_error((scenario.users.kind == UserSource::Kind::sumo
                                        ? "in the route files of " + scenario.sumo.config.string()
                                        : "in the users file " + scenario.users.file.string()) +
                                   ": " + e.what());
        }
        sumo_s += seconds_since(start);
        std::optional<CrowdFrame> frame = empty.pop();
        if (!frame) break;  // the swarm thread failed; its error is rethrown below
        frame->step = step;
        frame->time_s = source.time_s();
        reached_s = frame->time_s - begin_s;
        frame->users = crowd.users();  // into the frame's own buffers, reusing their capacity
        frame->joined = crowd.joined_last_update() > 0;
        if (users_every > 0 && step % users_every == 0) frame->ids = crowd.ids();
        if (overlap) {
          full.push(std::move(*frame));
        } else {
          swarm_side.process(*frame);
          empty.push(std::move(*frame));
        }
      }
    } catch (const RunInterrupted&) {
      stop_swarm_thread();
      throw;
    } catch (...) {
      stop_swarm_thread();
      // A sumo-gui in the terminal's process group got the same Ctrl-C and quit: the stop, not its error.
      if (stopped()) throw RunInterrupted(reached_s, scenario.run.duration_s);
      throw;
    }
    stop_swarm_thread();
    if (swarm_error) std::rethrow_exception(swarm_error);

    swarm_side.finish(summary);
    const uav::StageTimes& stages = swarm_side.stage_times();
    const double record_s = swarm_side.record_s();
    summary["steps"] = total_steps;
    summary["end_time_s"] = source.time_s();  // before finish_view, which may step SUMO on
    summary["persons_seen"] = crowd.total_seen();
    // Which predictor the user terms looked through (config.control has what was asked for): "plan"
    // only where the source had plans, else "velocity"; null without anticipation.
    summary["anticipation_predictor_used"] =
        *crowd.predictor_used() == '\0' ? json(nullptr) : json(crowd.predictor_used());
    if (view_request.swarm) {
      const auto drawing = Clock::now();
      (void)views.take(shown);  // else `shown` already is the last view published
      live_view->finish_view(shown);
      gui_s += seconds_since(drawing);
    }
    if (live_view != nullptr) {
      const ViewRecord view = live_view->view_record();
      summary["gui"] = {{"program", view.program},
                        {"delay_ms", view.delay_ms},
                        {"links", view.links},
                        {"screenshot", view.screenshot.empty() ? json(nullptr) : json(view.screenshot)},
                        {"screenshot_written", view.screenshot_written},
                        {"screenshot_error", view.screenshot_error.empty() ? json(nullptr) : json(view.screenshot_error)}};
      if (!view.screenshot_error.empty())
        fmt::print(stderr, "uavcosim: warning: no screenshot written to {}: {}\n", view.screenshot, view.screenshot_error);
    }
    summary["wall_time_s"] = {{"total", seconds_since(wall_start)},
                              {"sumo", sumo_s},
                              {"swarm", stages.total_s()},
                              {"recording", record_s},
                              {"swarm_stages",
                               {{"associate", stages.associate_s},
                                {"rates", stages.rates_s},
                                {"channel_switching", stages.channel_switching_s},
                                {"control", stages.control_s},
                                {"integrate", stages.integrate_s}}}};
    if (view_request.swarm) summary["wall_time_s"]["gui"] = gui_s;
    recorder.complete(summary);
    summary["status"] = "complete";
    return summary;
  } catch (const std::exception& e) {
    recorder.fail(summary, e.what());
    throw;
  }
}

}  // namespace cosim
