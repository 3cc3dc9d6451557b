#include "cosim/recorder.h"

#include "run/fixed_decimal.h"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace cosim {
namespace {

constexpr std::size_t flush_bytes = 1 << 20;

std::string io_error(const std::string& what, const std::filesystem::path& path) {
  return "cannot " + what + " " + path.string() + ": " + std::strerror(errno);
}

}  // namespace

void remove_stale_summary(const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::remove(out_dir / "summary.json", ec);
  if (ec) throw std::runtime_error("cannot remove old " + (out_dir / "summary.json").string() + ": " + ec.message());
}

RunRecorder::RunRecorder(std::filesystem::path out_dir) : out_dir_(std::move(out_dir)) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir_, ec);
  if (ec) throw std::runtime_error("cannot create output folder " + out_dir_.string() + ": " + ec.message());
  // A stale summary from an earlier run would claim these outputs complete while this run writes them.
  remove_stale_summary(out_dir_);
  open(timeseries_, "timeseries.csv",
       "time_s,users_premium,users_regular,served_frac_premium,served_frac_regular,mean_rate_premium_mbps,"
       "mean_rate_regular_mbps,satisfied_frac_premium,satisfied_frac_regular,fulfilment_premium,fulfilment_regular,"
       "uavs_alive,min_uav_separation_m,backhaul_connected\n");
  open(uavs_, "uavs.csv", "time_s,uav_id,x_m,y_m,z_m,vx_mps,vy_mps,channel,alive,n_users\n");
  open(users_, "users.csv", "time_s,person_id,class,x_m,y_m,uav_id,channel,sinr_db,rate_mbps,target_mbps\n");
}

RunRecorder::~RunRecorder() { close_all(); }

void RunRecorder::open(File& file, const std::string& name, const std::string& header) {
  file.final_path = out_dir_ / name;
  file.partial_path = out_dir_ / (name + ".partial");
  std::error_code ec;
  std::filesystem::remove(file.final_path, ec);
  file.handle = std::fopen(file.partial_path.c_str(), "wb");
  if (!file.handle) throw std::runtime_error(io_error("write", file.partial_path));
  file.buffer = header;
}

void RunRecorder::flush(File& file, bool force) {
  if (!file.handle || (!force && file.buffer.size() < flush_bytes)) return;
  if (std::fwrite(file.buffer.data(), 1, file.buffer.size(), file.handle) != file.buffer.size())
    throw std::runtime_error(io_error("write", file.partial_path));
  file.buffer.clear();
}

void RunRecorder::write_step(double time_s, const uav::QosMetrics& qos, const SwarmFigures& figures,
                             const uav::SwarmState& state, double altitude_m, const uav::Association& association) {
  auto out = std::back_inserter(timeseries_.buffer);
  fmt::format_to(out, FMT_COMPILE("{:.3f},{},{},{:.6f},{:.6f},{:.4f},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{},"), time_s, qos.premium.users,
                 qos.regular.users, qos.premium.served_frac, qos.regular.served_frac, qos.premium.mean_rate_mbps,
                 qos.regular.mean_rate_mbps, qos.premium.satisfied_frac, qos.regular.satisfied_frac,
                 qos.premium.fulfilment, qos.regular.fulfilment, figures.uavs_alive);
  if (std::isfinite(figures.min_uav_separation_m)) fmt::format_to(out, FMT_COMPILE("{:.3f}"), figures.min_uav_separation_m);
  fmt::format_to(out, FMT_COMPILE(",{}\n"), figures.backhaul_connected ? 1 : 0);
  flush(timeseries_, false);

  // "{:.3f},{},{:.3f},{:.3f},{:.1f},{:.4f},{:.4f},{},{},{}" a UAV (fixed_decimal.h: fmt's bytes).
  std::string& u = uavs_.buffer;
  std::string time_text, altitude_text;
  detail::append_fixed(time_text, time_s, 3);
  detail::append_fixed(altitude_text, altitude_m, 1);
  for (int i = 0; i < state.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    u += time_text;
    u.push_back(',');
    detail::append_int(u, i);
    u.push_back(',');
    detail::append_fixed(u, state.positions_m(0, i), 3);
    u.push_back(',');
    detail::append_fixed(u, state.positions_m(1, i), 3);
    u.push_back(',');
    u += altitude_text;
    u.push_back(',');
    detail::append_fixed(u, state.velocities_mps(0, i), 4);
    u.push_back(',');
    detail::append_fixed(u, state.velocities_mps(1, i), 4);
    u.push_back(',');
    detail::append_int(u, state.channels[k]);
    u.push_back(',');
    detail::append_int(u, static_cast<int>(state.alive[k]));
    u.push_back(',');
    detail::append_int(u, association.served[k]);
    u.push_back('\n');
  }
  flush(uavs_, false);
}

void RunRecorder::write_users(double time_s, const uav::Users& users, const std::vector<std::string>& ids,
                              const uav::SwarmState& state, const uav::Association& association,
                              const uav::UserQos& qos) {
  // A row: "{:.3f},{},{},{:.3f},{:.3f}," then "{},{},{:.3f},{:.4f},{:.4f}" (served) or ",,,{:.4f},{:.4f}",
  // with the numbers appended by fixed_decimal.h (fmt's bytes, faster: a row per walker adds up).
  std::string& out = users_.buffer;
  std::string time_text;
  detail::append_fixed(time_text, time_s, 3);
  time_text.push_back(',');
  for (int k = 0; k < users.size(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    out += time_text;
    out += ids[u];
    out.push_back(',');
    out += uav::to_string(users.classes[u]);
    out.push_back(',');
    detail::append_fixed(out, users.positions_m(0, k), 3);
    out.push_back(',');
    detail::append_fixed(out, users.positions_m(1, k), 3);
    out.push_back(',');
    const int serving = association.serving_uav[u];
    if (serving >= 0) {
      detail::append_int(out, serving);
      out.push_back(',');
      detail::append_int(out, state.channels[static_cast<std::size_t>(serving)]);
      out.push_back(',');
      detail::append_fixed(out, qos.sinr_db[u], 3);
      out.push_back(',');
      detail::append_fixed(out, qos.rate_mbps[u], 4);
    } else {
      out += ",,,";
      detail::append_fixed(out, 0.0, 4);
    }
    out.push_back(',');
    detail::append_fixed(out, users.target_rate_mbps[u], 4);
    out.push_back('\n');
  }
  flush(users_, false);
}

void RunRecorder::close_all() noexcept {
  for (File* f : {&timeseries_, &uavs_, &users_}) {
    if (f->handle) std::fclose(f->handle);
    f->handle = nullptr;
  }
}

void RunRecorder::write_summary(const nlohmann::json& summary) {
  const std::filesystem::path final_path = out_dir_ / "summary.json";
  const std::filesystem::path temporary = out_dir_ / "summary.json.tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << summary.dump(2) << '\n';
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(temporary, ec);  // leave nothing that looks like a summary
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  std::filesystem::rename(temporary, final_path);
}

void RunRecorder::complete(nlohmann::json summary) {
  for (File* f : {&timeseries_, &uavs_, &users_}) {
    flush(*f, true);
    if (std::fclose(f->handle) != 0) throw std::runtime_error(io_error("close", f->partial_path));
    f->handle = nullptr;
    std::filesystem::rename(f->partial_path, f->final_path);
  }
  summary["status"] = "complete";
  write_summary(summary);
}

void RunRecorder::fail(nlohmann::json summary, const std::string& error) noexcept {
  try {
    for (File* f : {&timeseries_, &uavs_, &users_}) flush(*f, true);
  } catch (...) {
    // The error being reported matters more than the partial rows.
  }
  close_all();
  try {
    summary["status"] = "failed";
    summary["error"] = error;
    write_summary(summary);
  } catch (...) {
  }
}

}  // namespace cosim
