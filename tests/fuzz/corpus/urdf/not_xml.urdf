<?xml version="1.0"?>
<!-- XML that does not parse: the link element is never closed. -->
<robot name="broken">
  <link name="base">
</robot>
