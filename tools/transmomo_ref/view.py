"""Views of a decoded 3D sequence: the official body basis (`get_body_basis`), rotation by
view angles about it, and orthographic projection, as the library's `retarget_view` does."""
import math

import numpy as np
import torch


def body_basis(x3):
    """x3: (15, 3, T) float64 -> basis with columns x, y, z (official get_body_basis)."""
    h = ((x3[2] - x3[5] + x3[9] - x3[12]) / 2).mean(-1)
    h /= np.linalg.norm(h)
    z = np.array([0.0, 0.0, 1.0])
    y = np.cross(h, z)
    y /= np.linalg.norm(y)
    xa = np.cross(y, z)
    return np.stack([xa, y, z], axis=1)


def rotate(basis, angles):
    """The basis turned by angles (x, unused, z): about the basis' first row, then about z."""
    ax, _, az = angles
    a = basis[0]
    cpm = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    rx = math.cos(ax) * np.eye(3) + math.sin(ax) * cpm + (1 - math.cos(ax)) * np.outer(a, a)
    rz = np.array([[math.cos(az), math.sin(az), 0], [-math.sin(az), math.cos(az), 0], [0, 0, 1]])
    return basis @ rx.T @ rz


def rotate_project_torch(x3, angles, project):
    """The same in float32 torch ops, one sequence at a time (B=1): the reference the
    official rotate_and_maybe_project_world computes without its batch-of-3 defect."""
    b = torch.from_numpy(rotate(body_basis(x3.astype(np.float64)), angles)).float()
    rows = b[[0, 2]] if project else b
    return torch.einsum("rc,jct->jrt", rows, torch.from_numpy(x3).float()).numpy()
