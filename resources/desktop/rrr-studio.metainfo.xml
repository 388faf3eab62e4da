<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.rrrstudio.rrr_studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>RRR Studio</name>
  <summary>Kinematics and control of a planar 3-RRR parallel robot</summary>
  <summary xml:lang="es">Cinemática y control de un robot paralelo planar 3-RRR</summary>
  <description>
    <p>
      RRR Studio poses a planar 3-RRR parallel robot and analyses it: inverse and direct
      position problems with every working and assembly mode, velocities and accelerations,
      singularities and the workspace. It edits the robot's geometry, plans and checks paths,
      exports pictures and drives the real prototype's stepper motors over GRBL or the PC
      parallel port.
    </p>
    <p xml:lang="es">
      RRR Studio posiciona un robot paralelo planar 3-RRR y lo analiza: problemas de posición
      inverso y directo con todos los modos de trabajo y de ensamble, velocidades y
      aceleraciones, singularidades y espacio de trabajo. Edita la geometría del robot, planea
      y comprueba trayectorias, exporta imágenes y mueve los motores del prototipo por GRBL o
      el puerto paralelo.
    </p>
  </description>
  <launchable type="desktop-id">rrr-studio.desktop</launchable>
  <provides>
    <binary>rrr-studio</binary>
    <binary>rrr</binary>
  </provides>
  <categories>
    <category>Engineering</category>
    <category>Science</category>
  </categories>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-16"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
