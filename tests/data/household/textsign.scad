cube([60,20,3]); translate([5,5,3]) linear_extrude(1.5) text("PAPER", size=10);
