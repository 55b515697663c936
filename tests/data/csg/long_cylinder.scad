// A long thin cylinder (r 3, h 46). Expected: 2 plane, 1 elliptic_cylinder.
$fn = 72;
cylinder(h = 46, r = 3);
