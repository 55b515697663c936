// A cylinder tilted off every axis. Expected: 2 plane, 1 elliptic_cylinder.
$fn = 72;
rotate([30, 20, 0]) cylinder(h = 20, r = 5);
