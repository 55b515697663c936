// A cone with its apex, tilted. Expected: 1 plane, 1 elliptic_cone.
$fn = 72;
rotate([0, 40, 0]) cylinder(h = 12, r1 = 6, r2 = 0);
