<?xml version="1.0"?>
<!-- an unclosed element: not well-formed XML -->
<robot name="broken">
  <link name="base">
  <link name="tool"/>
</robot>
