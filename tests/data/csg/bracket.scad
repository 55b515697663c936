// A bracket: a plate with round holes, a round boss, a tilted round rod.
// Expected: 8 plane, 5 elliptic_cylinder.
$fn = 72;
difference() {
  union() {
    cube([60, 40, 6]);                                          // 6 planes
    translate([45, 20, 0]) cylinder(h = 16, r = 8);             // boss side, its top a plane
    translate([15, 32, 3]) rotate([0, 60, 0]) cylinder(h = 30, r = 2.5);  // tilted rod, its end a plane
  }
  translate([8, 8, -1]) cylinder(h = 10, r = 3);               // hole
  translate([8, 32, -1]) cylinder(h = 10, r = 3);              // hole
  translate([45, 20, -1]) cylinder(h = 20, r = 4);             // bore through the boss
}
