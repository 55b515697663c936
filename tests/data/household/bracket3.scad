$fn=40; difference(){ union(){ cube([50,30,5]); cube([5,30,40]); translate([5,15,5]) rotate([0,0,0]) linear_extrude(0.01+0) square(0.01); }
 for(x=[15,35]) translate([x,15,-1]) cylinder(h=7,r=4); translate([-1,15,25]) rotate([0,90,0]) cylinder(h=7,r=6); }
