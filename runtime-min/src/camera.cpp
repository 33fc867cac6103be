// Camera targets (reference §6.11; the contract is CameraState in player.h).
//
// Semantics decisions taken here (the reference leaves the free modes
// implementation-specific, §13):
//   - POSITIONFREE and TARGETFREE move only the end they name; POSITIONTARGET
//     moves both, as POSITION does.
//   - The distance used by a rotation is the current one; a camera whose
//     position and target coincide keeps its target where it is.
//   - CAMERA selects no role (HOOPS animates the segment itself).
#include <cmath>

#include "state.h"

namespace hsfanim::rt {
namespace {

using fb::CameraRole;
using fb::InterpolatorKind;

Vec3 add(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 mul(Vec3 a, double k) {
    return {static_cast<float>(a.x * k), static_cast<float>(a.y * k), static_cast<float>(a.z * k)};
}
double length(Vec3 a) { return std::sqrt(double{a.x} * a.x + double{a.y} * a.y + double{a.z} * a.z); }

bool position_driven(CameraRole r) {
    return r == CameraRole::Position || r == CameraRole::PositionFree || r == CameraRole::PositionTarget;
}
bool free_role(CameraRole r) {
    return r == CameraRole::PositionFree || r == CameraRole::TargetFree || r == CameraRole::PositionTarget;
}

}  // namespace

void camera_apply(Player::State& s, const Channel& c, const TargetState& t) {
    const CameraRole role = c.camera;
    if (role == CameraRole::None || role == CameraRole::Camera) return;
    CameraState& cam = s.camera;
    const bool by_position = position_driven(role);
    const double d = length(sub(cam.target, cam.position));
    switch (c.ip->kind()) {
        case InterpolatorKind::Pos: {
            Vec3& moved = by_position ? cam.position : cam.target;
            Vec3& other = by_position ? cam.target : cam.position;
            const Vec3 delta = sub(t.translation, moved);
            moved = t.translation;
            if (role != CameraRole::PositionFree && role != CameraRole::TargetFree) other = add(other, delta);
            if (!c.ip->follow_path()) break;
            [[fallthrough]];  // a followed path turns the camera too
        }
        case InterpolatorKind::QuatRot:
        case InterpolatorKind::AxisRot: {
            const Mat4 r = compose({}, t.rotation, {1, 1, 1}, {});
            const Vec3 z = transform(r, {0, 0, 1});
            cam.up = transform(r, {0, 1, 0});
            if (by_position) {
                cam.target = add(cam.position, mul(z, d));
            } else {
                cam.position = sub(cam.target, mul(z, d));
            }
            break;
        }
        case InterpolatorKind::Scale: {
            if (free_role(role)) {
                cam.field[0] = cam.field[1] = static_cast<float>(t.scale.x * d);
                break;
            }
            if (d > 0) {
                const Vec3 dir = mul(sub(cam.target, cam.position), 1 / d);
                if (by_position) {
                    cam.target = add(cam.position, mul(dir, t.scale.x));
                } else {
                    cam.position = sub(cam.target, mul(dir, t.scale.x));
                }
            }
            if (t.scale.y > 0.001F) cam.field[0] = t.scale.x, cam.field[1] = t.scale.y;
            break;
        }
        default: break;
    }
}

}  // namespace hsfanim::rt
