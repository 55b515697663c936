// A cone frustum: r 13 → 9 over a height of 8. Expected: 2 plane, 1 elliptic_cone.
$fn = 72;
cylinder(h = 8, r1 = 13, r2 = 9);
