#include "hsfanim/model/document.h"

namespace hsfanim::model {

const char* element_name(InterpKind kind) {
    switch (kind) {
        case InterpKind::pos: return "PosInterpolator";
        case InterpKind::quat_rot: return "QuatRotInterpolator";
        case InterpKind::axis_rot: return "AxisRotInterpolator";
        case InterpKind::scale: return "ScaleInterpolator";
        case InterpKind::color: return "ColorInterpolator";
        case InterpKind::seg_switch: return "SegSwitchInterpolator";
        case InterpKind::att_switch: return "AttSwitchInterpolator";
        case InterpKind::vertex_morph: return "VertexMorphInterpolator";
        case InterpKind::color_morph: return "ColorMorphInterpolator";
        case InterpKind::trail: return "TrailInterpolator";
        case InterpKind::matrix: return "MatrixInterpolator";
        case InterpKind::seg_move: return "SegMoveInterpolator";
        case InterpKind::instance_create: return "InstanceCreateInterpolator";
    }
    return "Interpolator";
}

}  // namespace hsfanim::model
