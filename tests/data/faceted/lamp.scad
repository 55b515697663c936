// A lamp from coarse facets: a 16-facet cone shade on a 12-facet stem, a 20-facet base, a
// 10-facet bulb. The stem's facets meet at 30 degrees, the crease bound; with 6-digit
// coordinates half of its edges come out a little over it, half a little under.
union() {
  cylinder(r = 15, h = 3, $fn = 20);
  cylinder(r = 2, h = 40, $fn = 12);
  translate([0, 0, 32]) cylinder(r1 = 18, r2 = 8, h = 16, $fn = 16);
  translate([0, 0, 40]) sphere(r = 4, $fn = 10);
}
