// Expected: 74 plane, 25 cylinder (top, bottom, each tooth's two flanks and tip; the bore,
// the 24 arcs of the rim between the teeth). A 24-tooth plate gear, 4 mm thick, bore r 8.
difference() {
  linear_extrude(height=4) union() {
    circle(r=40, $fn=96);
    for (i = [0:23]) rotate(i * 15) translate([40, 0]) square([8, 5], center=true);
  }
  translate([0,0,-1]) cylinder(r=8, h=6, $fn=48);
}
