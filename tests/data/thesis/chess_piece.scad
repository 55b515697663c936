// A chess piece like the thesis's chess model: a base, a one-sheet hyperboloid neck, a collar
// and a ball for a crown (written for the test set; CC0).
$fn = 72;
// The neck: r(z) = 4 sqrt(1 + ((z - 20) / 8)^2) for z in 8 .. 30, revolved.
function neck(z) = 4 * sqrt(1 + pow((z - 20) / 8, 2));
union() {
  cylinder(h = 3, r = 10);                                      // base plate: plane + cylinder
  translate([0, 0, 3]) cylinder(h = 5, r1 = 9, r2 = neck(8));   // a cone up to the neck
  rotate_extrude() polygon(concat([[0, 8]], [for (i = [0 : 44]) [neck(8 + i * 0.5), 8 + i * 0.5]], [[0, 30]]));
  translate([0, 0, 30]) cylinder(h = 2, r = 7.5);               // collar
  translate([0, 0, 38]) sphere(r = 7);                          // crown
}
