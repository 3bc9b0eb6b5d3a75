<?xml version="1.0" encoding="UTF-8"?>
<!-- File types the workstation opens that shared-mime-info does not know: a flight (flight.json), an ENVI
     header and an ENVI spectral library. Installed to share/mime/packages. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-spectramap-flight">
    <comment>Spectramap flight</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="flight.json" weight="60"/>
  </mime-type>
  <mime-type type="application/x-envi-header">
    <comment>ENVI image header</comment>
    <sub-class-of type="text/plain"/>
    <magic priority="50"><match type="string" offset="0" value="ENVI"/></magic>
    <glob pattern="*.hdr"/>
  </mime-type>
  <mime-type type="application/x-envi-spectral-library">
    <comment>ENVI spectral library</comment>
    <glob pattern="*.sli"/>
  </mime-type>
</mime-info>
