$fn=50;
cylinder(h=60,r=10); translate([0,0,60]) cylinder(h=25,r1=10,r2=0); for(a=[0,120,240]) rotate([0,0,a]) translate([8,-1,0]) cube([12,2,20]);
translate([0,0,-8]) cylinder(h=8,r1=6,r2=9);
