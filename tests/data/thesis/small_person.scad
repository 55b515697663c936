// A "small people" figure like the thesis's: an ellipsoid body, a ball head, cylinder arms and
// legs (written for the test set; CC0).
$fn = 72;
union() {
  translate([0, 0, 34]) scale([9, 6, 13]) sphere(r = 1);          // body
  translate([0, 0, 53]) sphere(r = 6);                            // head
  for (s = [-1, 1]) {
    translate([s * 4, 0, 0]) cylinder(h = 26, r = 2.6);           // legs
    translate([s * 8, 0, 38]) rotate([0, s * 30, 0]) translate([0, 0, -16]) cylinder(h = 16, r = 2);  // arms
  }
}
