$fn=90; difference(){ cylinder(h=60,r1=15,r2=25); translate([0,0,1]) cylinder(h=60,r1=14.5,r2=24.5); }
