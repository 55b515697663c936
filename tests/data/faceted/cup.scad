// thin-walled cup with a handle
$fn=72;
difference() { cylinder(r1=20, r2=26, h=50); translate([0,0,2]) cylinder(r1=18.5, r2=24.5, h=50); }
translate([24,0,25]) rotate([90,0,0]) rotate_extrude(angle=360, $fn=48) translate([10,0]) circle(r=2.5, $fn=24);
