"""The bundled arms, each on its generated code: the planar arm of Sec. 6.1, the K-1207i
of Sec. 6.2, and the Panda, UR5 and xArm7 from their URDFs."""

from ._native import bundled

Planar3R = bundled("Planar3R")
"""The planar three-joint arm of Sec. 6.1 (Fig. 4, Fig. 5)."""
K1207i = bundled("K1207i")
"""The seven-joint K-1207i of Sec. 6.2 (Table 5)."""
Panda = bundled("Panda")
"""Franka Emika Panda, seven joints, from its URDF."""
UR5 = bundled("UR5")
"""Universal Robots UR5, six joints, from its URDF."""
XArm7 = bundled("XArm7")
"""UFACTORY xArm7, seven joints, from its URDF."""

ALL = (Planar3R, K1207i, Panda, UR5, XArm7)
"""Every bundled arm, in that order."""

__all__ = ["Planar3R", "K1207i", "Panda", "UR5", "XArm7", "ALL"]
