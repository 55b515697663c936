// hollow pipe with a torus elbow and flanges
$fn=64;
module pipe(r) { union() {
  cylinder(r=r, h=40);
  translate([30,0,40]) rotate([90,0,0]) rotate_extrude(angle=90) translate([30,0]) circle(r=r);
  translate([30,0,70]) rotate([0,90,0]) cylinder(r=r, h=40); } }
difference() { union() { pipe(10); cylinder(r=16, h=4); } translate([0,0,-0.01]) pipe(7); }
