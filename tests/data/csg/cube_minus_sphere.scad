// A cube with a sphere taken out of its middle. Expected: 6 plane, 1 ellipsoid.
$fn = 72;
difference() {
  cube(20, center = true);
  sphere(r = 12);
}
