#!/usr/bin/python3
"""Writes models/cups/nested_cups.xml: two clear PET cups, upside down and nested, for the
nested-cup selective-release task. Run from the repository root after changing a dimension.

Each cup is a six-sided truncated pyramid of thin wall panels (6 deg taper: a 100 mL tasting cup, 60 mm
tall, 50 mm across the base, 63 mm across the mouth, short enough that the gripper's fingers
clear its mouth) under a base disc (a round cup's facets would be narrower than the pads, which then bear on
the rigid neighbours). The two panels facing the gripper pads are compliant
patches: bodies on radial slides with a spring
(the wall's bending stiffness, 300-1000 N/m, randomised per episode), so a squeeze on the outer
cup presses its patches onto the inner cup's patches, and friction holds the inner cup until the
grip loosens. The inner cup's walls sit 1 mm (normal) inside the outer's (0.5 mm lets the cones
lock). Frame: origin at the centre of the outer cup's base (top, as the cups hang upside down),
z up, y the gripper's closing axis; both free bodies start at POS/QUAT below.
"""
import math

H = 0.060           # cup height
R_TOP = 0.025       # base radius (top when upside down)
TAN = math.tan(math.radians(6.0))
T = 0.001           # wall thickness
GAP = 0.001         # normal gap between the cups' walls
N = 6               # faces: each wider (31 mm) than the 22 mm pads, so only the panels carry
PATCHES = (1, 4)    # the squeeze; faces 1 and 4 point along +y and -y
MASS_WALL = 0.00025
MASS_BASE = 0.001
K_PATCH = 500.0     # N/m, nominal (the task randomises it)
# Placements: the outer base centre 20 mm above the TCP, y along the gripper's closing axis.
# Arm (nested_cups.xml): the home TCP (0.3069, 0, 0.4696), closing axis world (-0.707, -0.707, 0),
# a 135 deg turn about z. Handheld (nested_cups_handheld.xml): the device held with its TCP at
# (0.45, 0, 0.5), closing axis world y.
PLACEMENTS = {
    "nested_cups.xml": ("0.30690 0 0.48960", "0.382683 0 0 0.923880", "the arm gripper's"),
    "nested_cups_handheld.xml": ("0.45 0 0.52", "1 0 0 0", "the handheld device's"),
}
FRICTION = 0.35     # PET on PET
CONTACT = 'solref="0.002 1" solimp="0.95 0.99 0.001" condim="4"'
COS = 1.0 / math.sqrt(1.0 + TAN * TAN)
SIN = TAN * COS


def cup(name, offset, z_top, rgba):
    """offset: normal inward offset of the wall's mid-surface from the outer cup's (m)."""
    out = []
    dr = offset / COS
    r_mid = R_TOP + TAN * H / 2 - dr
    z_mid = z_top - H / 2
    # Outer panels overlap 2 % at the corners; the inner's stop short of them (1 mm gap at the
    # corners too); the outer's compliant panels are 80 % wide so they bear on the inner's
    # panels, not on its rigid corners.
    half_w = r_mid * math.tan(math.pi / N) * (1.02 if offset == 0.0 else 0.97)
    patch_scale = 0.8 if offset == 0.0 else 1.0
    half_l = H / (2 * COS)
    for i in range(N):
        phi = 2 * math.pi * i / N + math.pi / N
        er = (math.cos(phi), math.sin(phi), 0.0)
        et = (-math.sin(phi), math.cos(phi), 0.0)
        n = (COS * er[0], COS * er[1], SIN)
        pos = (r_mid * er[0], r_mid * er[1], z_mid)
        if i in PATCHES and offset != 0.0:  # the inner's panels stand 0.5 mm proud of its corners
            pos = tuple(pos[k] + 0.0005 * n[k] for k in range(3))
        xy = "%.6f %.6f %.6f %.6f %.6f %.6f" % (n + et)
        size = "%.5f %.5f %.5f" % (T / 2, half_w * (patch_scale if i in PATCHES else 1.0), half_l)
        # Collision bits (MuJoCo: contact if contype1 & conaffinity2 or contype2 & conaffinity1):
        # 1 world, pads and the outer's rigid walls; 2 outer panels; 4 inner panels; 8 inner
        # rigid walls. The outer panels bear on the pads and the inner panels only: the
        # polygon corners of the inner cup would otherwise catch their edges.
        if offset == 0.0:
            bits = 'contype="2" conaffinity="5"' if i in PATCHES else 'contype="1" conaffinity="9"'
        else:
            bits = 'contype="4" conaffinity="3"' if i in PATCHES else 'contype="8" conaffinity="1"'
        geom = ('<geom name="%s_wall%d" type="box" size="%s" xyaxes="%s" mass="%g" '
                'rgba="%s" friction="%g 0.005 0.0001" ' + bits + ' %s/>')
        if i in PATCHES:
            out.append(('      <body name="%s_patch%d" pos="%.6f %.6f %.6f">\n'
                        '        <joint name="%s_patch%d" type="slide" axis="%.6f %.6f %.6f" '
                        'stiffness="%g" damping="0.05" armature="0.0005" range="-0.0005 0.006" '
                        'limited="true"/>\n        ' + geom % (name, i, size, xy, MASS_WALL, rgba,
                                                         FRICTION, CONTACT) + '\n      </body>')
                       % (name, i, pos[0], pos[1], pos[2], name, i, -n[0], -n[1], -n[2], K_PATCH))
        else:
            out.append(('      <geom name="%s_wall%d" type="box" size="%s" pos="%.6f %.6f %.6f" '
                        'xyaxes="%s" mass="%g" rgba="%s" friction="%g 0.005 0.0001" ' + bits +
                        ' %s/>')
                       % (name, i, size, pos[0], pos[1], pos[2], xy, MASS_WALL, rgba, FRICTION,
                          CONTACT))
    base_bits = 'contype="1" conaffinity="9"' if offset == 0.0 else 'contype="8" conaffinity="1"'
    out.append(('      <geom name="%s_base" type="cylinder" size="%.5f %.5f" pos="0 0 %.6f" '
                'mass="%g" rgba="%s" friction="%g 0.005 0.0001" ' + base_bits + ' %s/>')
               % (name, R_TOP - dr - 0.001, T / 2, z_top - T / 2, MASS_BASE, rgba, FRICTION,
                  CONTACT))
    return "\n".join(out)


def main():
    inner_offset = T + GAP
    inner_top = -0.002  # the inner's base 2 mm below the outer's
    for fname, (pos, quat, who) in PLACEMENTS.items():
        xml = ['<!-- Generated by models/cups/make_cups.py (see its docstring): the two nested cups',
               '     as free bodies held between %s pads; include in <worldbody>. -->' % who,
               '<mujoco>',
               '  <body name="cup_outer" pos="%s" quat="%s">' % (pos, quat),
               '    <freejoint name="cup_outer"/>',
               cup("outer", 0.0, 0.0, "0.85 0.92 1 0.35"),
               '  </body>',
               '  <body name="cup_inner" pos="%s" quat="%s">' % (pos, quat),
               '    <freejoint name="cup_inner"/>',
               cup("inner", inner_offset, inner_top, "0.8 0.9 1 0.35"),
               '  </body>',
               '</mujoco>', '']
        open("models/cups/" + fname, "w").write("\n".join(xml))


if __name__ == "__main__":
    main()
