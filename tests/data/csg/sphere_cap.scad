// A sphere's cap above a plane cut. Expected: 1 plane, 1 ellipsoid.
$fn = 72;
intersection() {
  sphere(r = 10);
  translate([-20, -20, 3]) cube([40, 40, 20]);
}
