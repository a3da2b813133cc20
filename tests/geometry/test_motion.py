import numpy as np
import pytest

from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.colliders import ColliderBox, ColliderSphere, Keyframe, Motion, pack_colliders
from clothsim.geometry.motion import POSE_WIDTH, collider_pose


def pose_at(collider, t):
    packed = pack_colliders((collider,))
    out = np.empty(POSE_WIDTH)
    collider_pose(t, packed.rest_pose[0], packed.motion[0], packed.keyframes, out)
    return out[:3], out[3:12].reshape(3, 3), out[12:15], out[15:18]


def test_constant_velocity_and_spin():
    box = ColliderBox(center=(1.0, 0.0, 0.0), rotation=(0.0, 0.0, 30.0),
                      motion=Motion(velocity=(0.0, 2.0, 0.0), angular_velocity=(0.0, 0.0, np.pi)))  # fmt: skip
    center, rotation, velocity, omega = pose_at(box, 0.5)
    np.testing.assert_allclose(center, (1.0, 1.0, 0.0))
    np.testing.assert_allclose(rotation, rotation_matrix_xyz((0.0, 0.0, 30.0 + 90.0)), atol=1e-12)
    np.testing.assert_allclose(velocity, (0.0, 2.0, 0.0))
    np.testing.assert_allclose(omega, (0.0, 0.0, np.pi))


def test_keyframes_interpolate_and_hold():
    keys = (Keyframe(t=1.0, center=(0.0, 0.0, 0.0)), Keyframe(t=3.0, center=(2.0, 0.0, 4.0), rotation=(90.0, 0.0, 0.0)))
    sphere = ColliderSphere(radius=0.1, motion=Motion(keyframes=keys))
    center, rotation, velocity, omega = pose_at(sphere, 2.0)
    np.testing.assert_allclose(center, (1.0, 0.0, 2.0))
    np.testing.assert_allclose(velocity, (1.0, 0.0, 2.0))
    np.testing.assert_allclose(rotation, rotation_matrix_xyz((45.0, 0.0, 0.0)), atol=1e-12)  # slerp halfway
    np.testing.assert_allclose(omega, (np.radians(90.0) / 2.0, 0.0, 0.0), atol=1e-12)
    before, after = pose_at(sphere, 0.0), pose_at(sphere, 9.0)
    np.testing.assert_allclose(before[0], (0.0, 0.0, 0.0))
    np.testing.assert_allclose(after[0], (2.0, 0.0, 4.0))
    np.testing.assert_allclose(after[1], rotation_matrix_xyz((90.0, 0.0, 0.0)), atol=1e-12)
    assert not np.any(before[2]) and not np.any(after[3])


def test_moving_collider_distance_follows_its_pose():
    sphere = ColliderSphere(center=(0.0, 0.0, 0.0), radius=0.5, motion=Motion(velocity=(1.0, 0.0, 0.0)))
    assert sphere.signed_distance([[2.0, 0.0, 0.0]], t=1.0)[0][0] == pytest.approx(0.5)
    assert sphere.signed_distance([[2.0, 0.0, 0.0]], t=0.0)[0][0] == pytest.approx(1.5)


def test_motion_is_velocities_or_keyframes():
    with pytest.raises(ValueError, match="not both"):
        Motion(velocity=(1.0, 0.0, 0.0), keyframes=(Keyframe(t=0.0),))
    with pytest.raises(ValueError, match="increase"):
        Motion(keyframes=(Keyframe(t=1.0), Keyframe(t=1.0)))
