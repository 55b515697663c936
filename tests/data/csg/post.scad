// A thin cylinder post (r 2) on a square base. Expected: 7 plane, 1 elliptic_cylinder.
$fn = 72;
union() {
  translate([-10, -10, 0]) cube([20, 20, 4]);
  cylinder(h = 34, r = 2);
}
