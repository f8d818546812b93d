"""Eq. 2-3 and Eq. 5 against scipy's Rotation and plain numpy, and the guide's §6.2 numbers."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import vakhum
from conftest import guide_quantities


def test_rotation_matrix_is_scipys_rotvec():
    rng = np.random.default_rng(6)
    theta = rng.uniform(-180, 180, size=(500, 3)) / np.sqrt(3)
    theta[:5] = [[0, 0, 0], [1e-9, 0, 0], [180, 0, 0], [0, 179.999, 0], [-1e-4, 2e-4, 0]]
    expected = Rotation.from_rotvec(np.radians(theta)).as_matrix()
    np.testing.assert_allclose(vakhum.rotation_matrix(theta), expected, atol=1e-13)
    np.testing.assert_allclose(vakhum.rotation_matrix(theta[7]), expected[7], atol=1e-13)
    np.testing.assert_allclose(vakhum.rotation_matrix(np.radians(theta), degrees=False), expected, atol=1e-13)


def test_rotation_vector_is_scipys_as_rotvec():
    rotations = Rotation.random(400, random_state=8)
    expected = np.degrees(rotations.as_rotvec())  # angle in [0, 180]
    got = vakhum.rotation_vector(rotations.as_matrix())
    np.testing.assert_allclose(got, expected, atol=1e-9)
    np.testing.assert_allclose(vakhum.rotation_vector(rotations.as_matrix()[3], degrees=False),
                               rotations.as_rotvec()[3], atol=1e-12)


def test_skew_matrix_is_the_cross_product():
    v, u = np.array([0.3, -1.2, 2.0]), np.array([4.0, 0.5, -0.25])
    np.testing.assert_allclose(vakhum.skew_matrix(v) @ u, np.cross(v, u), atol=1e-15)


def test_guide_urp_rotation(data_dir):
    # §6.2: the URP of the right thigh, theta in degrees, R printed to 4 decimals.
    g = guide_quantities(data_dir, "guide_example_6_2_6_3")
    theta = g["URPRTH"][1][:3]
    tolerance, printed = g["R_URPRTH"]
    np.testing.assert_allclose(vakhum.rotation_matrix(theta), np.reshape(printed, (3, 3)), atol=tolerance + 1e-12)
    np.testing.assert_allclose(np.radians(theta), g["theta_URPRTH_rad"][1], atol=g["theta_URPRTH_rad"][0] + 1e-12)


def test_relative_motion_is_eq5():
    at_frame, reference = np.eye(4), np.eye(4)
    at_frame[:3, :3] = Rotation.from_rotvec([0.1, -0.2, 0.3]).as_matrix()
    at_frame[:3, 3] = [10, 20, 30]
    reference[:3, :3] = Rotation.from_rotvec([-0.4, 0.1, 0.05]).as_matrix()
    reference[:3, 3] = [-5, 7, 1]
    R = at_frame[:3, :3] @ reference[:3, :3].T  # Eq. 5
    d = -R @ reference[:3, 3] + at_frame[:3, 3]
    got = vakhum.relative_motion(at_frame, reference)
    np.testing.assert_allclose(got[:3, :3], R, atol=1e-14)
    np.testing.assert_allclose(got[:3, 3], d, atol=1e-12)
    np.testing.assert_array_equal(got[3], [0, 0, 0, 1])
    with pytest.raises(ValueError, match="0 0 0 1"):
        vakhum.relative_motion(np.ones((4, 4)), reference)
