// A tilted capsule: the hull of two spheres. Expected: 1 elliptic_cylinder, 2 ellipsoid.
$fn = 72;
rotate([0, 35, 20]) hull() {
  sphere(r = 5);
  translate([0, 0, 20]) sphere(r = 5);
}
