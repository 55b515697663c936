// A chess queen: revolved profile of cylinders, cones and a ball on top.
// Expected: 2 plane, 4 elliptic_cylinder, 3 elliptic_cone, 1 ellipsoid.
$fn = 72;
union() {
  rotate_extrude() polygon([[0, 0], [14, 0], [14, 4], [11, 6], [11, 9], [6, 30], [6, 34], [10, 38], [10, 41], [0, 41]]);
  translate([0, 0, 45]) sphere(r = 4.5);
}
