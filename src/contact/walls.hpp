#pragma once
// Straight walls for lab scenes: the four sides of the domain, fixed or moving at a set
// velocity along their inward normal (biaxial compression, shear boxes).
//
// A wall is the line n·x = s with unit inward normal n. An element of radius r at x overlaps
// it by δ = r − (n·x − s) when δ > 0 and feels, along n,
//   F_n = k_w δ − γ_w m v_n,          v_n = (v − u_w)·n, γ_w = 2 ζ_w sqrt(k_w / m)
// (a spring-dashpot with damping ratio ζ_w against an infinitely massive wall moving at u_w),
// floored at 0 (no adhesion), and a tangential friction force opposing the slip velocity
// v_t = (v − u_w) − v_n n, regularised by the same damping:
//   F_t = −min(μ_w F_n, γ_w m |v_t|) v_t / |v_t|.
// The reaction −(F_n n + F_t) is summed per wall (N) for lab stress measurements.
//
// A glued wall (walls.<side>.glue: true; uniaxial tension) holds, instead, the mobile elements
// that start within walls.glue_distance of it (gap n·x − s − r < glue_distance at the first
// force pass) at their initial distance d0 = n·x − s from it, pulling as well as pushing:
//   F_n = −k_w ((n·x − s) − d0) − γ_w m v_n          (along n, either sign),
// with no tangential force (the grip leaves lateral contraction free: uniaxial stress).
// Elements not glued feel the ordinary contact above. A wall moving outward (negative
// velocity) then pulls its glued elements with it. The glued set is taken at the first pass
// and kept with the walls' positions and reactions in the restart state (Model::save_state:
// wall.glue_ready, wall.glued_count, wall.glued_id, wall.glued_at, wall.glued_d0), so a
// restarted run pulls the same elements from the same rest distances.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "elements/element_store.hpp"

namespace floes {

class Schema;
class Config;
struct Domain;

struct Wall {
  double nx = 0, ny = 0;    // inward unit normal
  double position = 0;      // s in n·x = s, m
  double velocity = 0;      // wall speed along n, m s-1 (positive: moving into the domain)
  std::string side;         // "left", "right", "bottom", "top"
  double force_x = 0, force_y = 0;  // reaction on the wall over the last pass, N
  bool glue = false;            // hold the elements that start next to it (see above)
  double glue_distance = 0;     // m, largest initial gap n·x − s − r of a glued element
  bool glue_ready = false;      // the glued set has been taken
  std::vector<std::int64_t> glued_id;   // element ids
  std::vector<std::size_t> glued_at;    // their last known store index
  std::vector<double> glued_d0;         // their initial distance n·x − s, m
};

struct WallParams {
  double kn = 0;             // wall stiffness, N m-1
  double damping_ratio = 0;  // ζ_w, 1
  double mu = 0;             // wall friction, 1
};

/// Add wall forces to fx, fy of every mobile element; records the reaction on each wall.
void add_wall_forces(std::vector<Wall>& walls, const WallParams& p, ElementStore& elements);
/// Move each wall by dt along its normal.
void move_walls(std::vector<Wall>& walls, double dt);

/// Keys walls.{left,right,bottom,top}.enabled/velocity/offset/glue and
/// walls.kn/damping_ratio/mu/glue_distance.
void declare_wall_config(Schema& schema);
/// The walls the config enables, on the sides of the domain (a side along a periodic
/// direction cannot have a wall: ConfigError).
std::vector<Wall> make_walls(const Config& config, const Domain& domain, WallParams& params);

}  // namespace floes
