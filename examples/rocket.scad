// Rocket: cylinder body, cone nose, three box fins (written for quadcraft's tests; CC0).
$fn = 64;
union() {
  cylinder(h = 30, r = 4);
  translate([0,0,30]) cylinder(h = 10, r1 = 4, r2 = 0);
  for (a = [0, 120, 240]) rotate([0,0,a]) translate([3,-0.5,0]) cube([5, 1, 8]);
}
