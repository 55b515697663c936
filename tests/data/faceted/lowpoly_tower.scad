// A coarse faceted export: a 12-facet sphere on a 10-facet cylinder, a 9-facet cone beside them.
// The sphere's lowest ring meets the cylinder's top in a ring about 1 mm wide on paper at 150 mm.
union() {
  cylinder(r = 10, h = 20, $fn = 10);
  translate([0, 0, 20]) sphere(r = 10, $fn = 12);
  translate([18, 0, 0]) cylinder(r1 = 6, r2 = 0, h = 25, $fn = 9);
}
