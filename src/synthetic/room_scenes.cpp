#include <array>

#include "synthetic/det_math.hpp"
#include "synthetic/object_stream.hpp"
#include "synthetic/scene_builders.hpp"

namespace uno::synthetic {
namespace {

enum ObjectKind : std::uint32_t { kRoomShell = 1, kFurniture };

constexpr double kFloorY = 1.5;  // both rooms: the camera flies/walks ~1.5 m above the floor
// Seeded jitter of furniture: small enough to keep every piece clear of the
// camera's volume (checked by the min-depth test over whole sequences).
constexpr double kJitterM = 0.1;
constexpr double kJitterScale = 0.1;
constexpr double kJitterYawDeg = 8.0;

struct RoomSpec {
  double center_y;  // rooms are centred on x = z = 0
  double half_x, half_y, half_z;
  double wall_texel_m, floor_texel_m, ceiling_texel_m;
  double wall_grey_lo, wall_grey_hi;
};

// A room as an inward-facing box with separate wall, floor and ceiling styles.
Status add_room(std::uint64_t seed, const RoomSpec& spec, Scene* scene) {
  Box room;
  room.center_w = Vec3(0.0, spec.center_y, 0.0);
  room.half_extent_m = Vec3(spec.half_x, spec.half_y, spec.half_z);
  room.inward = true;
  ObjectStream walls(seed, object_id(kRoomShell, 0));
  room.faces = kFacePosX | kFaceNegX | kFacePosZ | kFaceNegZ;
  UNO_TRY(scene->add_box(room, surface_style(&walls, spec.wall_texel_m, spec.wall_grey_lo, spec.wall_grey_hi, 1.2, 0.3),
                         walls.texture_seed()));
  ObjectStream floor(seed, object_id(kRoomShell, 1));
  room.faces = kFacePosY;  // +y (down) is the floor
  UNO_TRY(scene->add_box(room, surface_style(&floor, spec.floor_texel_m, 70.0, 120.0, 1.0, 0.3), floor.texture_seed()));
  ObjectStream ceiling(seed, object_id(kRoomShell, 2));
  room.faces = kFaceNegY;
  return scene->add_box(room, surface_style(&ceiling, spec.ceiling_texel_m, 150.0, 200.0, 1.5, 0.25),
                        ceiling.texture_seed());
}

// A piece of furniture standing on the floor (or on top of another piece
// when base_y is given): footprint centre (x, z), half extents, yaw.
struct Piece {
  double x, z;
  double half_x, half_y, half_z;
  double yaw_deg;
  double base_y;      // y of its bottom face (the floor, a desk top, ...)
  std::uint8_t faces;
  double texel_m;
  double largest_shape_m;
};

constexpr std::uint8_t kVisibleFaces = kAllFaces & ~kFacePosY;  // never seen from below

Status add_piece(std::uint64_t seed, std::uint32_t index, const Piece& piece, Scene* scene) {
  ObjectStream rng(seed, object_id(kFurniture, index));
  const double scale = 1.0 + rng.uniform(-kJitterScale, kJitterScale);
  Box box;
  box.half_extent_m = Vec3(piece.half_x, piece.half_y, piece.half_z) * scale;
  // One draw per statement: the order in which a call's arguments are
  // evaluated is unspecified, and GCC's differs between x86-64 and aarch64.
  const double jitter_x_m = rng.uniform(-kJitterM, kJitterM);
  const double jitter_z_m = rng.uniform(-kJitterM, kJitterM);
  box.center_w = Vec3(piece.x + jitter_x_m, piece.base_y - box.half_extent_m.y(), piece.z + jitter_z_m);
  box.R_world_box = rotation_about_y((piece.yaw_deg + rng.uniform(-kJitterYawDeg, kJitterYawDeg)) * kDegToRad);
  box.faces = piece.faces;
  return scene->add_box(box, surface_style(&rng, piece.texel_m, 40.0, 210.0, piece.largest_shape_m, 0.35),
                        rng.texture_seed());
}

template <std::size_t N>
Status add_pieces(std::uint64_t seed, const std::array<Piece, N>& pieces, Scene* scene) {
  for (std::size_t i = 0; i < N; ++i) UNO_TRY(add_piece(seed, static_cast<std::uint32_t>(i), pieces[i], scene));
  return ok_status();
}

// Drone room: the flight volume is |x| < 1.3, |z| < 1, |y| < 0.4 around the
// origin; furniture stands along the walls, the pillar 1.5 m off the path.
constexpr RoomSpec kDroneRoom = {-0.5, 5.0, 2.0, 4.0, 0.015, 0.015, 0.02, 110.0, 190.0};
constexpr double kT = 0.015;  // furniture texel
constexpr std::array<Piece, 10> kDroneFurniture = {{
    {4.6, -0.5, 0.3, 1.0, 1.4, 0.0, kFloorY, kVisibleFaces, kT, 0.6},      // shelf, right wall
    {-4.6, 1.5, 0.3, 1.0, 1.0, 0.0, kFloorY, kVisibleFaces, kT, 0.6},      // shelf, left wall
    {-3.2, 3.0, 0.5, 0.5, 0.5, 0.0, kFloorY, kVisibleFaces, kT, 0.5},      // crate
    {-2.2, 3.2, 0.35, 0.35, 0.35, 20.0, kFloorY, kVisibleFaces, kT, 0.4},  // crate
    {3.0, 3.1, 0.6, 0.45, 0.45, -15.0, kFloorY, kVisibleFaces, kT, 0.5},   // crate
    {3.0, 3.1, 0.3, 0.3, 0.3, 5.0, kFloorY - 0.85, kVisibleFaces, kT, 0.3}, // crate on the crate
    {-2.9, -0.3, 0.25, 2.0, 0.25, 0.0, kFloorY, kVisibleFaces, kT, 0.4},   // pillar to the ceiling
    {3.0, 1.2, 0.8, 0.375, 0.5, 0.0, kFloorY, kVisibleFaces, kT, 0.5},     // table
    {-0.8, 3.45, 0.8, 0.6, 0.4, 0.0, kFloorY, kVisibleFaces, kT, 0.6},     // cabinet, far wall
    {0.9, 3.7, 0.7, 0.45, 0.02, 0.0, -0.3, kFaceNegZ, kT, 0.4},            // poster panel
}};

// Office: the walker stays within x in [-0.4, 0.4], z in [-1.1, -0.5].
constexpr RoomSpec kOffice = {0.0, 4.0, 1.5, 3.0, 0.012, 0.012, 0.015, 140.0, 200.0};
constexpr double kDeskTopY = kFloorY - 0.75;
constexpr double kO = 0.01;  // office furniture texel
constexpr std::array<Piece, 11> kOfficeFurniture = {{
    {-1.3, 2.5, 0.8, 0.375, 0.4, 0.0, kFloorY, kVisibleFaces, kO, 0.5},         // desk
    {1.1, 2.5, 0.7, 0.375, 0.4, 0.0, kFloorY, kVisibleFaces, kO, 0.5},          // desk
    {-1.3, 2.65, 0.3, 0.2, 0.03, 0.0, kDeskTopY, kVisibleFaces, kO, 0.2},       // monitor
    {1.1, 2.65, 0.28, 0.19, 0.03, -10.0, kDeskTopY, kVisibleFaces, kO, 0.2},    // monitor
    {-1.3, 2.3, 0.22, 0.015, 0.08, 0.0, kDeskTopY, kVisibleFaces, kO, 0.1},     // keyboard
    {-3.75, 0.0, 0.2, 1.0, 0.9, 0.0, kFloorY, kVisibleFaces, kO, 0.4},          // shelf, left wall
    {3.75, 1.2, 0.2, 1.2, 0.8, 0.0, kFloorY, kVisibleFaces, kO, 0.4},           // shelf, right wall
    {2.9, 2.6, 0.45, 0.5, 0.35, 0.0, kFloorY, kVisibleFaces, kO, 0.4},          // cabinet
    {0.0, 2.9, 0.9, 0.55, 0.015, 0.0, 0.0, kFaceNegZ, kO, 0.5},               // whiteboard
    {-0.4, 1.7, 0.25, 0.25, 0.25, 30.0, kFloorY, kVisibleFaces, kO, 0.3},       // chair
    {-2.8, 2.6, 0.3, 0.45, 0.3, 10.0, kFloorY, kVisibleFaces, kO, 0.3},         // bin/box
}};

}  // namespace

Status build_drone_scene(std::uint64_t seed, Scene* scene) {
  UNO_TRY(add_room(seed, kDroneRoom, scene));
  return add_pieces(seed, kDroneFurniture, scene);
}

Status build_handheld_scene(std::uint64_t seed, Scene* scene) {
  UNO_TRY(add_room(seed, kOffice, scene));
  return add_pieces(seed, kOfficeFurniture, scene);
}

}  // namespace uno::synthetic
