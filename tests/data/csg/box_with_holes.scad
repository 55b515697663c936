// A box with two round through holes. Expected: 6 plane, 2 elliptic_cylinder.
$fn = 72;
difference() {
  cube([30, 20, 10]);
  translate([8, 10, -1]) cylinder(h = 12, r = 3);
  translate([22, 10, -1]) cylinder(h = 12, r = 4);
}
