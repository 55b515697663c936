// Expected: 2 plane (top, bottom), 2 cylinder (hole, rim). A 2 mm washer, r 20 to 75.
difference() { cylinder(r=75, h=2, $fn=96); translate([0,0,-1]) cylinder(r=20, h=4, $fn=96); }
