#include "morphcheck/sim/snapshot.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

namespace morphcheck::sim {

WorldSnapshot take_snapshot(const World& world) {
  WorldSnapshot s;
  s.time_s = world.time_s();
  s.arena_side_m = world.def().arena_side_m;
  for (BodyId id = 0; id < world.body_count(); ++id) {
    BodySnapshot b;
    b.socket = world.is_socket(id);
    b.pose = world.pose(id);
    b.side_m = b.socket ? world.def().socket_side_m : world.def().robot_side_m;
    b.state = world.state(id);
    b.beacons = world.beacons(id);
    s.bodies.push_back(std::move(b));
  }
  s.joints = world.docked_pairs();
  return s;
}

std::string state_colour(const std::string& state) {
  // The swarm states in cool colours, the organism states in warm ones.
  struct Named { const char* state; const char* colour; };
  static constexpr Named kNamed[] = {
      {"Flocking", "#9e9e9e"},   {"LocateBeacon", "#42a5f5"}, {"Alignment", "#ffb300"},
      {"Docking", "#ef6c00"},    {"Recover", "#8d6e63"},      {"InOrganism", "#2e7d32"},
      {"Recruitment", "#c62828"}, {"Disassembly", "#8e24aa"}, {"Socket", "#212121"},
      {"Dead", "#000000"},       {"", "#bdbdbd"}};
  for (const Named& n : kNamed) {
    if (state == n.state) return n.colour;
  }
  std::uint32_t h = 2166136261u;  // FNV-1a: a stable hue per name
  for (char c : state) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  return fmt::format("hsl({},60%,50%)", h % 360);
}

namespace {

/// One body as an SVG group, in centimetres with y up (the caller flips).
std::string body_svg(const BodySnapshot& b) {
  const double cm = 100.0;
  const double half = b.side_m * cm / 2;
  std::string g = fmt::format(R"svg(<g transform="translate({:.2f} {:.2f}) rotate({:.2f})">)svg", b.pose.x * cm,
                              b.pose.y * cm, b.pose.heading * 180.0 / 3.14159265358979323846);
  g += fmt::format(R"svg(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="{}" stroke="#000" stroke-width="0.3"/>)svg",
                   -half, -half, 2 * half, 2 * half, state_colour(b.state));
  if (!b.socket) {  // the front face
    g += fmt::format(R"svg(<line x1="{0:.2f}" y1="{1:.2f}" x2="{0:.2f}" y2="{2:.2f}" stroke="#fff" stroke-width="1"/>)svg",
                     half - 0.8, -half * 0.6, half * 0.6);
  }
  for (Face f : kFaces) {
    if (!has(b.beacons, f)) continue;
    const double a = face_angle(f);
    g += fmt::format(R"svg(<circle cx="{:.2f}" cy="{:.2f}" r="1.2" fill="#ffeb3b" stroke="#f57f17" stroke-width="0.3"/>)svg",
                     (half + 1.2) * std::cos(a), (half + 1.2) * std::sin(a));
  }
  return g + "</g>";
}

}  // namespace

std::string svg_snapshot(const WorldSnapshot& s) {
  const double half = s.arena_side_m * 50.0;  // centimetres
  std::string out = fmt::format(
      R"svg(<svg xmlns="http://www.w3.org/2000/svg" viewBox="{:.1f} {:.1f} {:.1f} {:.1f}" width="800" height="800">)svg",
      -half - 5, -half - 5, 2 * half + 10, 2 * half + 10);
  out += fmt::format("<title>t = {:.1f} s</title>", s.time_s);
  out += fmt::format(R"svg(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="#fafafa" stroke="#333" stroke-width="4"/>)svg",
                     -half, -half, 2 * half, 2 * half);
  out += R"svg(<g transform="scale(1 -1)">)svg";  // world y points up
  for (const BodySnapshot& b : s.bodies) out += body_svg(b);
  for (const DockedPair& j : s.joints) {
    const Pose& a = s.bodies[j.body].pose;
    const Pose& n = s.bodies[j.newcomer].pose;
    out += fmt::format(R"svg(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="#1a237e" stroke-width="1.5"/>)svg",
                       a.x * 100, a.y * 100, n.x * 100, n.y * 100);
  }
  out += "</g>";
  out += fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="14" font-family="sans-serif">t = {:.1f} s</text>)svg",
                     -half + 4, -half + 16, s.time_s);
  return out + "</svg>\n";
}

}  // namespace morphcheck::sim
