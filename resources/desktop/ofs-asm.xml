<?xml version="1.0" encoding="UTF-8"?>
<!-- OFS flight programs: .asm files open in the IDE. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="text/x-ofs-asm">
    <sub-class-of type="text/plain"/>
    <comment>OFS flight program</comment>
    <glob pattern="*.asm"/>
  </mime-type>
</mime-info>
