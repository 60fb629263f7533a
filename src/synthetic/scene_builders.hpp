// The scenes of the motion profiles. Layouts are drawn from the seed with
// uno::Prng; every object's draws come from its own stream
// (Prng::mix(seed, object id)), so a longer street keeps the buildings of a
// shorter one and changing one object never reshuffles the others.
#pragma once

#include <cstdint>

#include "synthetic/scene.hpp"
#include "uno/result.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::synthetic {

// The scene of a profile's sequence of `frames` frames. The car's street
// is sized for max(frames, default length): a shorter drive sees exactly
// the scene of the default one.
Status build_profile_scene(MotionProfile profile, int frames, std::uint64_t seed, Scene* scene);

// Street canyon along +z from behind the start to street_end_z, where a
// building closes the street so that no ray escapes along it.
Status build_car_scene(std::uint64_t seed, double street_end_z, Scene* scene);

// 10 x 8 x 4 m room (x in [-5, 5], z in [-4, 4], floor at y = 1.5) with
// shelves, crates and a pillar kept away from the drone's flight volume.
Status build_drone_scene(std::uint64_t seed, Scene* scene);

// 8 x 6 x 3 m office (x in [-4, 4], z in [-3, 3], floor at y = 1.5) with
// desks, monitors, shelves and a cabinet.
Status build_handheld_scene(std::uint64_t seed, Scene* scene);

}  // namespace uno::synthetic
