"""A pinocchio ``Model`` of a serial chain, built from the same TOML as the symbolic derivation
(used by the pinocchio oracle and by the load-time check that M(q) is not singular)."""

import numpy as np


def pinocchio_model(model):
    """``pin.Model`` of a :class:`~symrep.models.serial_chain.SerialChain`: one revolute or
    prismatic joint per entry, placed at ``(origin_rotation, origin_xyz)`` in its parent, carrying
    its link's inertia, with the drive's armature; one frame per ``[[frames]]`` entry (and the tip)."""
    import pinocchio as pin   # heavy: imported on first use

    pmodel = pin.Model()
    pmodel.name = model.name
    pmodel.gravity = pin.Motion(np.array(model.gravity), np.zeros(3))
    parent = 0
    for joint in model.joints:
        placement = pin.SE3(np.array(joint.origin_rotation), np.array(joint.origin_xyz))
        joint_model = (pin.JointModelPrismaticUnaligned if joint.prismatic
                       else pin.JointModelRevoluteUnaligned)(np.array(joint.axis))
        parent = pmodel.addJoint(parent, joint_model, placement, joint.name)
        link = joint.link
        inertia = pin.Inertia(link.mass, np.array(link.com), np.array(link.inertia))
        pmodel.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
        pmodel.armature[pmodel.idx_vs[parent]] = joint.armature
    for frame in model.frames or (model.tip,):
        joint_id = frame.joint + 1
        parent_frame = pmodel.getFrameId(model.joints[frame.joint].name)
        pmodel.addFrame(pin.Frame(frame.name, joint_id, parent_frame,
                                  pin.SE3(np.array(frame.origin_rotation), np.array(frame.origin_xyz)),
                                  pin.FrameType.OP_FRAME))
    return pmodel
