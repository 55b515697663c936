// 40-tooth spur gear wheel with a bore and a hub
$fn=96;
module tooth_profile(n, r_root, r_tip) {
  pts = [for (i=[0:n-1]) each [
    [r_root*cos(360*i/n), r_root*sin(360*i/n)],
    [r_tip*cos(360*(i+0.3)/n), r_tip*sin(360*(i+0.3)/n)],
    [r_tip*cos(360*(i+0.5)/n), r_tip*sin(360*(i+0.5)/n)],
    [r_root*cos(360*(i+0.8)/n), r_root*sin(360*(i+0.8)/n)]]];
  polygon(pts);
}
difference() {
  union() {
    linear_extrude(8) tooth_profile(40, 38, 42);
    cylinder(r=10, h=14);
  }
  translate([0,0,-1]) cylinder(r=4, h=20);
}
