// A tilted box with a round boss on one face and a round pocket in another.
// Expected: 8 plane, 2 elliptic_cylinder.
$fn = 72;
rotate([20, 30, 10]) difference() {
  union() {
    cube([30, 20, 12]);
    translate([15, 10, 12]) cylinder(h = 6, r = 5);
  }
  translate([-1, 10, 6]) rotate([0, 90, 0]) cylinder(h = 8, r = 3);
}
