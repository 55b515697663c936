// A cube bored through along all three axes: each bore is cut in two by the others.
// Expected: 6 plane, 6 elliptic_cylinder.
$fn = 72;
difference() {
  cube(20, center = true);
  cylinder(h = 22, r = 5, center = true);
  rotate([90, 0, 0]) cylinder(h = 22, r = 5, center = true);
  rotate([0, 90, 0]) cylinder(h = 22, r = 5, center = true);
}
