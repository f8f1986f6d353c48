# expect: 7:9: robot.urdf: not_xml.urdf is not a URDF (see its errors)
# expect-file: urdf/not_xml.urdf:6:3: not well-formed XML: mismatched tag
kind: cell
name: urdf_syntax
robot:
  home: [0, 0, 0, 0, 0, 0, 0]
  urdf: urdf/not_xml.urdf
