$fn=24;
for(i=[0:5:355]) hull(){ rotate([0,0,i]) translate([30+8*cos(3*i),0,8*sin(3*i)]) sphere(r=5); rotate([0,0,i+5]) translate([30+8*cos(3*(i+5)),0,8*sin(3*(i+5))]) sphere(r=5); }
