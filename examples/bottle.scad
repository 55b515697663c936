// Bottle: cylinder body, cone shoulder, cylinder neck (written for quadcraft's tests; CC0).
$fn = 72;
union() {
  cylinder(h = 20, r = 6);                       // body
  translate([0,0,20]) cylinder(h = 6, r1 = 6, r2 = 2);   // shoulder cone
  translate([0,0,26]) cylinder(h = 5, r = 2);    // neck
}
