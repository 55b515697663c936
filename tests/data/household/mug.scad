$fn=64;
difference(){ cylinder(h=40,r=20); translate([0,0,3]) cylinder(h=40,r=17); }
translate([20,0,20]) rotate([90,0,0]) rotate_extrude(angle=360) translate([10,0]) circle(r=3);
