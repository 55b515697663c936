// chess rook: revolved body with crenellations
$fn=32;
difference() { union() { cylinder(r=12, h=4); cylinder(r1=9, r2=7, h=30); translate([0,0,30]) cylinder(r=10, h=8); }
  translate([0,0,33]) cylinder(r=7, h=10);
  for (a=[0:60:300]) rotate(a) translate([0,-1.5,34]) cube([12,3,6]); }
