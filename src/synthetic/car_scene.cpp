#include <algorithm>
#include <cmath>

#include "synthetic/det_math.hpp"
#include "synthetic/motion.hpp"
#include "synthetic/object_stream.hpp"
#include "synthetic/scene_builders.hpp"

namespace uno::synthetic {
namespace {

// Cross-section of the street (x, metres from its axis; y down, road at y = 1.6).
constexpr double kRoadY = kCarCameraHeightM;
constexpr double kRoadHalfWidth = 6.0;
constexpr double kSidewalkOuterX = 9.0;  // building fronts start here
constexpr double kSidewalkHeight = 0.15;
constexpr double kLotOuterX = 22.0;      // yards behind the buildings, seen through alleys
constexpr double kStreetStartZ = -30.0;  // behind the first frame: never in view
constexpr double kBackWallHeight = 15.0;
constexpr double kEndWallHeight = 30.0;

// Texel sizes: fine where the camera passes close, coarse where it only
// sees a surface from afar (yards, end wall) or obliquely (building sides).
constexpr double kRoadTexelM = 0.03;
constexpr double kRoadSegmentM = 40.0;
constexpr double kNearTexelM = 0.05;
constexpr double kSideTexelM = 0.08;
constexpr double kFarTexelM = 0.12;
constexpr double kCarTexelM = 0.03;
constexpr double kPoleTexelM = 0.02;

// Building lots along each side.
constexpr double kMinBuildingLength = 10.0, kMaxBuildingLength = 28.0;
constexpr double kMinBuildingHeight = 7.0, kMaxBuildingHeight = 24.0;
constexpr double kMinBuildingDepth = 8.0, kMaxBuildingDepth = 12.0;
constexpr double kMaxSetback = 0.8;
constexpr std::uint32_t kAlleyPercent = 35;
constexpr double kMinAlley = 3.0, kMaxAlley = 6.0;

// Parked cars in slots along the kerb, poles along the sidewalk.
constexpr double kCarSlotM = 6.5;
constexpr std::uint32_t kParkedPercent = 45;
constexpr double kKerbGapM = 0.3;
constexpr double kFirstObjectZ = -10.0;
constexpr double kPoleX = 6.4;
constexpr double kPoleHalfWidth = 0.07, kPoleHalfHeight = 2.5;
constexpr double kMinPoleSpacing = 15.0, kMaxPoleSpacing = 30.0;

enum ObjectKind : std::uint32_t { kGround = 1, kSidewalk, kBuilding, kParkedCar, kPole, kWalls };

std::uint32_t side_index(int side, std::uint32_t i) { return (side > 0 ? 0x80000000u : 0u) | i; }

// The face of a box on this side of the street that looks at the road.
std::uint8_t street_face(int side) { return side < 0 ? kFacePosX : kFaceNegX; }

// A horizontal rectangle seen from above (normal -y): s along x, t along z.
Quad ground_quad(double x0, double x1, double z0, double z1, const TextureStyle& style, std::uint64_t seed) {
  Quad q;
  q.origin_w = Vec3(x0, kRoadY, z0);
  q.axis_s_w = Vec3::UnitX();
  q.axis_t_w = Vec3::UnitZ();
  q.size_s_m = x1 - x0;
  q.size_t_m = z1 - z0;
  q.style = style;
  q.texture_seed = seed;
  return q;
}

Status add_ground(std::uint64_t seed, double z1, Scene* scene) {
  // The road is the nearest surface and fills the bottom of every frame:
  // fine texels, in segments so that no texture map gets too large.
  std::uint32_t segment = 0;
  for (double z = kStreetStartZ; z < z1; z += kRoadSegmentM, ++segment) {
    ObjectStream road(seed, object_id(kGround, segment));
    TextureStyle style = surface_style(&road, kRoadTexelM, 90.0, 120.0, 0.8, 0.3);
    style.grain_amplitude = 14.0;
    UNO_TRY(scene->add_quad(ground_quad(-kRoadHalfWidth, kRoadHalfWidth, z, std::min(z + kRoadSegmentM, z1), style,
                                        road.texture_seed())));
  }
  for (int side = -1; side <= 1; side += 2) {
    ObjectStream lot(seed, object_id(kGround, side_index(side, 0x7fffffffu)));
    const TextureStyle lot_style = surface_style(&lot, kFarTexelM, 70.0, 130.0, 3.0, 0.3);
    const double xa = side * kSidewalkOuterX, xb = side * kLotOuterX;
    UNO_TRY(scene->add_quad(ground_quad(std::min(xa, xb), std::max(xa, xb), kStreetStartZ, z1, lot_style,
                                        lot.texture_seed())));

    ObjectStream walk(seed, object_id(kSidewalk, side_index(side, 0)));
    Box kerb;
    const double mid_x = side * 0.5 * (kRoadHalfWidth + kSidewalkOuterX);
    kerb.center_w = Vec3(mid_x, kRoadY - 0.5 * kSidewalkHeight, 0.5 * (kStreetStartZ + z1));
    kerb.half_extent_m = Vec3(0.5 * (kSidewalkOuterX - kRoadHalfWidth), 0.5 * kSidewalkHeight, 0.5 * (z1 - kStreetStartZ));
    kerb.faces = kFaceNegY | street_face(side);
    UNO_TRY(scene->add_box(kerb, surface_style(&walk, kNearTexelM, 130.0, 170.0, 0.8, 0.3), walk.texture_seed()));
  }
  return ok_status();
}

// The far walls of the yards (x = +-22) and the building closing the street.
Status add_enclosure(std::uint64_t seed, double z1, Scene* scene) {
  for (int side = -1; side <= 1; side += 2) {
    ObjectStream rng(seed, object_id(kWalls, side_index(side, 0)));
    Quad q;
    q.style = surface_style(&rng, kFarTexelM, 90.0, 160.0, 4.0, 0.35);
    q.texture_seed = rng.texture_seed();
    q.origin_w = Vec3(side * kLotOuterX, kRoadY - kBackWallHeight, kStreetStartZ);
    if (side < 0) {  // faces +x: s down, t along the street
      q.axis_s_w = Vec3::UnitY(), q.axis_t_w = Vec3::UnitZ();
      q.size_s_m = kBackWallHeight, q.size_t_m = z1 - kStreetStartZ;
    } else {  // faces -x
      q.axis_s_w = Vec3::UnitZ(), q.axis_t_w = Vec3::UnitY();
      q.size_s_m = z1 - kStreetStartZ, q.size_t_m = kBackWallHeight;
    }
    UNO_TRY(scene->add_quad(q));
  }
  ObjectStream rng(seed, object_id(kWalls, 1));
  Quad end;  // faces -z, towards the approaching camera
  end.style = surface_style(&rng, kFarTexelM, 100.0, 160.0, 5.0, 0.35);
  end.texture_seed = rng.texture_seed();
  end.origin_w = Vec3(-kLotOuterX, kRoadY - kEndWallHeight, z1);
  end.axis_s_w = Vec3::UnitY(), end.axis_t_w = Vec3::UnitX();
  end.size_s_m = kEndWallHeight, end.size_t_m = 2.0 * kLotOuterX;
  return scene->add_quad(end);
}

Status add_buildings(std::uint64_t seed, double z1, Scene* scene) {
  for (int side = -1; side <= 1; side += 2) {
    double z = kStreetStartZ;
    for (std::uint32_t i = 0; z < z1; ++i) {
      ObjectStream rng(seed, object_id(kBuilding, side_index(side, i)));
      const double length = rng.uniform(kMinBuildingLength, kMaxBuildingLength);
      const double height = rng.uniform(kMinBuildingHeight, kMaxBuildingHeight);
      const double depth = rng.uniform(kMinBuildingDepth, kMaxBuildingDepth);
      const double front_x = kSidewalkOuterX + rng.uniform(0.0, kMaxSetback);
      const double alley = rng.chance(kAlleyPercent) ? rng.uniform(kMinAlley, kMaxAlley) : 0.0;
      Box box;
      box.center_w = Vec3(side * (front_x + 0.5 * depth), kRoadY - 0.5 * height, z + 0.5 * length);
      box.half_extent_m = Vec3(0.5 * depth, 0.5 * height, 0.5 * length);
      // Tops, backs and +z ends are never in view of a camera driving up the street.
      box.faces = street_face(side);
      TextureStyle front = surface_style(&rng, kNearTexelM, 80.0, 175.0, 2.5, 0.35);
      front.noise_amplitude = 55.0;
      UNO_TRY(scene->add_box(box, front, rng.texture_seed()));
      box.faces = kFaceNegZ;
      UNO_TRY(scene->add_box(box, surface_style(&rng, kSideTexelM, 80.0, 175.0, 2.5, 0.35), rng.texture_seed() + 8));
      z += length + alley;
    }
  }
  return ok_status();
}

Status add_street_objects(std::uint64_t seed, double z1, Scene* scene) {
  for (int side = -1; side <= 1; side += 2) {
    std::uint32_t i = 0;
    for (double z = kFirstObjectZ; z < z1 - kCarSlotM; z += kCarSlotM, ++i) {
      ObjectStream rng(seed, object_id(kParkedCar, side_index(side, i)));
      if (!rng.chance(kParkedPercent)) continue;
      const double length = rng.uniform(4.0, 4.8), width = rng.uniform(1.7, 1.9), height = rng.uniform(1.4, 1.6);
      Box car;
      car.center_w = Vec3(side * (kRoadHalfWidth - kKerbGapM - 0.5 * width), kRoadY - 0.5 * height,
                          z + rng.uniform(0.5 * length, kCarSlotM - 0.5 * length));
      car.half_extent_m = Vec3(0.5 * width, 0.5 * height, 0.5 * length);
      car.R_world_box = rotation_about_y(rng.uniform(-2.0, 2.0) * kDegToRad);
      car.faces = kFaceNegY | kFaceNegZ | street_face(side);
      UNO_TRY(scene->add_box(car, surface_style(&rng, kCarTexelM, 40.0, 210.0, 0.8, 0.3), rng.texture_seed()));
    }
    i = 0;
    for (double z = kFirstObjectZ;; ++i) {
      ObjectStream rng(seed, object_id(kPole, side_index(side, i)));
      z += rng.uniform(kMinPoleSpacing, kMaxPoleSpacing);
      if (z >= z1) break;
      Box pole;
      pole.center_w = Vec3(side * kPoleX, kRoadY - kSidewalkHeight - kPoleHalfHeight, z);
      pole.half_extent_m = Vec3(kPoleHalfWidth, kPoleHalfHeight, kPoleHalfWidth);
      pole.faces = kFaceNegZ | street_face(side);
      UNO_TRY(scene->add_box(pole, surface_style(&rng, kPoleTexelM, 50.0, 200.0, 0.15, 0.3), rng.texture_seed()));
    }
  }
  return ok_status();
}

}  // namespace

Status build_car_scene(std::uint64_t seed, double street_end_z, Scene* scene) {
  scene->has_sky = true;
  UNO_TRY(add_ground(seed, street_end_z, scene));
  UNO_TRY(add_enclosure(seed, street_end_z, scene));
  UNO_TRY(add_buildings(seed, street_end_z, scene));
  return add_street_objects(seed, street_end_z, scene);
}

}  // namespace uno::synthetic
