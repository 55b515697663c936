$fn=48;
difference(){ union(){ rotate([0,90,0]) cylinder(h=80,r=10,center=true); cylinder(h=40,r=10); }
 rotate([0,90,0]) cylinder(h=82,r=8,center=true); cylinder(h=42,r=8); }
