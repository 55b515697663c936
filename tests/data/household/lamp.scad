$fn=60;
cylinder(h=5,r=25); cylinder(h=50,r=3); translate([0,0,50]) difference(){ cylinder(h=30,r1=30,r2=15); translate([0,0,-0.01]) cylinder(h=30.02,r1=28,r2=13); }
