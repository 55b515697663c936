// A standing figure: base plate, two legs, a cone skirt, a body, a head, two thin arms.
// Expected: 9 plane, 5 elliptic_cylinder, 2 elliptic_cone, 1 ellipsoid (the ring left of the
// shoulders top under the head is under 1 cm² of paper and joins a neighbour).
$fn = 72;
union() {
  translate([-20, -15, -3]) cube([40, 30, 3]);                    // 6 planes (top has the legs)
  for (x = [-5, 5]) translate([x, 0, 0]) cylinder(h = 40, r = 3);  // 2 cylinders
  translate([0, 0, 40]) cylinder(h = 8, r1 = 13, r2 = 9);         // cone skirt, its underside a plane
  translate([0, 0, 48]) cylinder(h = 20, r = 9);                  // body cylinder
  translate([0, 0, 68]) cylinder(h = 4, r1 = 9, r2 = 4);          // shoulders cone, its top a plane
  translate([0, 0, 78]) sphere(r = 7);                            // head
  for (s = [-1, 1]) translate([s * 8, 0, 64]) rotate([0, s * 150, 0]) cylinder(h = 26, r = 2);  // arms
}
