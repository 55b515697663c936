linear_extrude(height=40, twist=720, slices=80) translate([2,0]) circle(r=6,$fn=24);
