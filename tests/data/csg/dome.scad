// A hemisphere on a cylinder. Expected: 1 plane, 1 elliptic_cylinder, 1 ellipsoid.
$fn = 72;
union() {
  cylinder(h = 10, r = 8);
  translate([0, 0, 10]) sphere(r = 8);
}
