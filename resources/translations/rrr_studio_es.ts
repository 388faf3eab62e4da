<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
<context>
    <name>QObject</name>
    <message>
        <source>stopped</source>
        <translation>detenido</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>cannot use the robot “%1”: %2</source>
        <translation>no se puede usar el robot «%1»: %2</translation>
    </message>
</context>
<context>
    <name>rrr</name>
    <message>
        <source>refused: it would change the working mode (machine %1, model %2)</source>
        <translation>rechazado: cambiaría el modo de trabajo (máquina %1, modelo %2)</translation>
    </message>
    <message>
        <source>refused: the target pose is not valid</source>
        <translation>rechazado: la posición objetivo no es válida</translation>
    </message>
    <message>
        <source>refused: it would leave the workspace (chain %1 cannot reach)</source>
        <translation>rechazado: saldría del espacio de trabajo (la cadena %1 no alcanza)</translation>
    </message>
    <message>
        <source>refused: it would cross a singularity (type II, platform)</source>
        <translation>rechazado: cruzaría una singularidad (tipo II, plataforma)</translation>
    </message>
    <message>
        <source>refused: it would cross a singularity (type I, chain %1 stretched or folded)</source>
        <translation>rechazado: cruzaría una singularidad (tipo I, cadena %1 estirada o plegada)</translation>
    </message>
    <message>
        <source>refused: crank %1 would jump; the path changes branch</source>
        <translation>rechazado: la manivela %1 saltaría; la trayectoria cambia de rama</translation>
    </message>
</context>
<context>
    <name>rrr::DirectPanel</name>
    <message>
        <source>Crank angles</source>
        <translation>Ángulos de las manivelas</translation>
    </message>
    <message>
        <source>Crank E%1 of chain %2, turned by motor M%2</source>
        <translation>Manivela E%1 de la cadena %2, movida por el motor M%2</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Aplicar</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>The thesis's start cranks: 9°, 115°, 235°</source>
        <translation>Manivelas iniciales de la tesis: 9°, 115°, 235°</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>En vivo</translation>
    </message>
    <message>
        <source>Solve as soon as a value changes</source>
        <translation>Resolver en cuanto cambie un valor</translation>
    </message>
    <message>
        <source>Platform and passive links</source>
        <translation>Plataforma y eslabones pasivos</translation>
    </message>
    <message>
        <source>X_pot</source>
        <translation>X_pot</translation>
    </message>
    <message>
        <source>Y_pot</source>
        <translation>Y_pot</translation>
    </message>
    <message>
        <source>θ_pot</source>
        <translation>θ_pot</translation>
    </message>
    <message>
        <source>θ%1: passive link E%1 of chain %2</source>
        <translation>θ%1: eslabón pasivo E%1 de la cadena %2</translation>
    </message>
    <message>
        <source>Assembly modes</source>
        <translation>Modos de ensamble</translation>
    </message>
    <message>
        <source>Every platform pose that closes with these cranks; pick one to draw it</source>
        <translation>Todas las posiciones de la plataforma que cierran con estas manivelas; elija una para dibujarla</translation>
    </message>
    <message>
        <source>%1.  X %2  Y %3  θ_pot %4  (%5)</source>
        <translation>%1.  X %2  Y %3  θ_pot %4  (%5)</translation>
    </message>
    <message>
        <source>near a singularity</source>
        <translation>cerca de una singularidad</translation>
    </message>
</context>
<context>
    <name>rrr::ExportDialog</name>
    <message>
        <source>Export image</source>
        <translation>Exportar imagen</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Ancho</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Alto</translation>
    </message>
    <message>
        <source>%1× (PNG only)</source>
        <translation>%1× (solo PNG)</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Escala</translation>
    </message>
    <message>
        <source>Caption with robot, pose and angles</source>
        <translation>Pie de figura con robot, posición y ángulos</translation>
    </message>
    <message>
        <source>Leave empty for the default caption</source>
        <translation>Déjelo vacío para el pie de figura predeterminado</translation>
    </message>
    <message>
        <source>Caption text</source>
        <translation>Texto del pie</translation>
    </message>
</context>
<context>
    <name>rrr::ImageExport</name>
    <message>
        <source>%1 · P = (%2, %3) %4 · θ_pot = %5 · mode %6 · %7</source>
        <translation>%1 · P = (%2, %3) %4 · θ_pot = %5 · modo %6 · %7</translation>
    </message>
    <message>
        <source>The image size %1×%2 is outside %3…%4 pixels.</source>
        <translation>El tamaño de imagen %1×%2 está fuera de %3…%4 píxeles.</translation>
    </message>
    <message>
        <source>The scale %1 is outside 0.25…8.</source>
        <translation>La escala %1 está fuera de 0.25…8.</translation>
    </message>
    <message>
        <source>Cannot write “%1”.</source>
        <translation>No se puede escribir «%1».</translation>
    </message>
    <message>
        <source>The image would be too large (%1 pixels).</source>
        <translation>La imagen sería demasiado grande (%1 píxeles).</translation>
    </message>
    <message>
        <source>“%1” is neither a .png nor a .svg file.</source>
        <translation>«%1» no es un archivo .png ni .svg.</translation>
    </message>
</context>
<context>
    <name>rrr::InversePanel</name>
    <message>
        <source>Platform pose</source>
        <translation>Posición de la plataforma</translation>
    </message>
    <message>
        <source>X of the operation point P</source>
        <translation>X del punto terminal P</translation>
    </message>
    <message>
        <source>Y of the operation point P</source>
        <translation>Y del punto terminal P</translation>
    </message>
    <message>
        <source>Platform angle: direction from platform point 3 to P, from +x, counter-clockwise</source>
        <translation>Ángulo de la plataforma: dirección del punto 3 de la plataforma a P, desde +x, en sentido antihorario</translation>
    </message>
    <message>
        <source>X_pot</source>
        <translation>X_pot</translation>
    </message>
    <message>
        <source>Y_pot</source>
        <translation>Y_pot</translation>
    </message>
    <message>
        <source>θ_pot</source>
        <translation>θ_pot</translation>
    </message>
    <message>
        <source>Elbow sign of chains 1, 2, 3: + when crank × link points out of the screen</source>
        <translation>Signo del codo de las cadenas 1, 2, 3: + cuando manivela × eslabón sale de la pantalla</translation>
    </message>
    <message>
        <source>Working mode</source>
        <translation>Modo de trabajo</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Aplicar</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>The thesis's start pose: X = 0, Y = 1000, θ = 150° (scaled to the robot)</source>
        <translation>Posición inicial de la tesis: X = 0, Y = 1000, θ = 150° (a la escala del robot)</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>En vivo</translation>
    </message>
    <message>
        <source>Solve as soon as a value changes</source>
        <translation>Resolver en cuanto cambie un valor</translation>
    </message>
    <message>
        <source>Joint angles</source>
        <translation>Ángulos de las articulaciones</translation>
    </message>
    <message>
        <source>θ%1: crank E%1, driven by motor M%2</source>
        <translation>θ%1: manivela E%1, movida por el motor M%2</translation>
    </message>
    <message>
        <source>θ%1: passive link E%1</source>
        <translation>θ%1: eslabón pasivo E%1</translation>
    </message>
    <message>
        <source>θ%1  crank, chain %2</source>
        <translation>θ%1  manivela, cadena %2</translation>
    </message>
    <message>
        <source>θ%1  passive link, chain %2</source>
        <translation>θ%1  eslabón pasivo, cadena %2</translation>
    </message>
</context>
<context>
    <name>rrr::JogMotorDialog</name>
    <message>
        <source>Motor settings</source>
        <translation>Ajustes de los motores</translation>
    </message>
    <message>
        <source>Steps/rev</source>
        <translation>Pasos/vuelta</translation>
    </message>
    <message>
        <source>Microsteps</source>
        <translation>Micropasos</translation>
    </message>
    <message>
        <source>Gear ratio</source>
        <translation>Relación de engranes</translation>
    </message>
    <message>
        <source>Invert direction</source>
        <translation>Invertir sentido</translation>
    </message>
    <message>
        <source>Soft limits</source>
        <translation>Límites por software</translation>
    </message>
    <message>
        <source>Min crank angle</source>
        <translation>Ángulo mínimo de la manivela</translation>
    </message>
    <message>
        <source>Max crank angle</source>
        <translation>Ángulo máximo de la manivela</translation>
    </message>
    <message>
        <source>Max speed</source>
        <translation>Velocidad máxima</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Aceleración</translation>
    </message>
    <message>
        <source>M%1</source>
        <translation>M%1</translation>
    </message>
    <message>
        <source>Motor turns per crank turn (122/28 on the prototype)</source>
        <translation>Vueltas del motor por vuelta de la manivela (122/28 en el prototipo)</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source> °/s²</source>
        <translation> °/s²</translation>
    </message>
</context>
<context>
    <name>rrr::JogPanel</name>
    <message>
        <source>Connection</source>
        <translation>Conexión</translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation>Simulada</translation>
    </message>
    <message>
        <source>GRBL (serial)</source>
        <translation>GRBL (serie)</translation>
    </message>
    <message>
        <source>Parallel port</source>
        <translation>Puerto paralelo</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>Accionamiento</translation>
    </message>
    <message>
        <source>No hardware: the motors are simulated.</source>
        <translation>Sin hardware: los motores se simulan.</translation>
    </message>
    <message>
        <source>Serial port, or any device path</source>
        <translation>Puerto serie, o cualquier ruta de dispositivo</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Actualizar</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Puerto</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baudios</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <source>M%1 (θ%2)</source>
        <translation>M%1 (θ%2)</translation>
    </message>
    <message>
        <source>Joint jog</source>
        <translation>Movimiento por articulación</translation>
    </message>
    <message>
        <source>Continuous (hold)</source>
        <translation>Continuo (mantener pulsado)</translation>
    </message>
    <message>
        <source>1 step</source>
        <translation>1 paso</translation>
    </message>
    <message>
        <source>0.1°</source>
        <translation>0.1°</translation>
    </message>
    <message>
        <source>1°</source>
        <translation>1°</translation>
    </message>
    <message>
        <source>5°</source>
        <translation>5°</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Paso</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>M%1</source>
        <translation>M%1</translation>
    </message>
    <message>
        <source>−</source>
        <translation>−</translation>
    </message>
    <message>
        <source>+</source>
        <translation>+</translation>
    </message>
    <message>
        <source>Hold for a continuous jog; keys %1</source>
        <translation>Mantenga pulsado para un movimiento continuo; teclas %1</translation>
    </message>
    <message>
        <source>Platform jog (current working mode)</source>
        <translation>Movimiento de la plataforma (modo de trabajo actual)</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>φ</source>
        <translation>φ</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Máquina</translation>
    </message>
    <message>
        <source>Go to model pose</source>
        <translation>Ir a la posición del modelo</translation>
    </message>
    <message>
        <source>Follow the model</source>
        <translation>Seguir al modelo</translation>
    </message>
    <message>
        <source>Set zero: model cranks</source>
        <translation>Fijar cero: manivelas del modelo</translation>
    </message>
    <message>
        <source>Declare the machine to be at the cranks shown by the model now</source>
        <translation>Declarar que la máquina está ahora en las manivelas que muestra el modelo</translation>
    </message>
    <message>
        <source>Set zero: home (9°, 115°, 235°)</source>
        <translation>Fijar cero: inicio (9°, 115°, 235°)</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Reiniciar</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>Desbloquear</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>Configure controller</source>
        <translation>Configurar controlador</translation>
    </message>
    <message>
        <source>Write $100..$132 from the motor settings</source>
        <translation>Escribir $100..$132 a partir de los ajustes de los motores</translation>
    </message>
    <message>
        <source>Motor settings…</source>
        <translation>Ajustes de los motores…</translation>
    </message>
    <message>
        <source>E-STOP (Esc)</source>
        <translation>PARO DE EMERGENCIA (Esc)</translation>
    </message>
    <message>
        <source>Controller configured from the motor settings</source>
        <translation>Controlador configurado con los ajustes de los motores</translation>
    </message>
    <message>
        <source>Configuration failed: %1</source>
        <translation>La configuración falló: %1</translation>
    </message>
    <message>
        <source>Choose a serial port or type its path</source>
        <translation>Elija un puerto serie o escriba su ruta</translation>
    </message>
    <message>
        <source>Type the parallel port device, e.g. /dev/parport0</source>
        <translation>Escriba el dispositivo del puerto paralelo, p. ej. /dev/parport0</translation>
    </message>
    <message>
        <source>Platform jog refused: %1</source>
        <translation>Movimiento de la plataforma rechazado: %1</translation>
    </message>
    <message>
        <source>Platform jog refused: the machine's cranks do not assemble the robot (set zero first)</source>
        <translation>Movimiento de la plataforma rechazado: las manivelas de la máquina no ensamblan el robot (fije el cero primero)</translation>
    </message>
    <message>
        <source>Platform jog %1</source>
        <translation>Movimiento de la plataforma %1</translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>Paro de emergencia</translation>
    </message>
    <message>
        <source>Follow stopped: %1</source>
        <translation>Seguimiento detenido: %1</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <source>%1°  (%2 steps)</source>
        <translation>%1°  (%2 pasos)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>jog cancelled</source>
        <translation>movimiento cancelado</translation>
    </message>
    <message>
        <source>Move ended: %1</source>
        <translation>Movimiento terminado: %1</translation>
    </message>
    <message>
        <source>Motor settings refused: %1</source>
        <translation>Ajustes de los motores rechazados: %1</translation>
    </message>
    <message>
        <source>Motor settings saved</source>
        <translation>Ajustes de los motores guardados</translation>
    </message>
</context>
<context>
    <name>rrr::RobotModel</name>
    <message>
        <source>The robot “%1” cannot be assembled at its home pose.</source>
        <translation>El robot «%1» no se puede ensamblar en su posición inicial.</translation>
    </message>
    <message>
        <source>The pose is not a number.</source>
        <translation>La posición no es un número.</translation>
    </message>
    <message>
        <source>The system had no solution: the pose is not valid.</source>
        <translation>El sistema no tuvo solución: la posición no es válida.</translation>
    </message>
    <message>
        <source>Working mode %1 cannot reach the current pose.</source>
        <translation>El modo de trabajo %1 no alcanza la posición actual.</translation>
    </message>
    <message>
        <source>The crank angles are not numbers.</source>
        <translation>Los ángulos de las manivelas no son números.</translation>
    </message>
    <message>
        <source>No solution was found: these cranks leave the platform free to move.</source>
        <translation>No se encontró solución: con estas manivelas la plataforma queda libre de moverse.</translation>
    </message>
    <message>
        <source>No solution was found: no assembly mode closes with these cranks.</source>
        <translation>No se encontró solución: ningún modo de ensamble cierra con estas manivelas.</translation>
    </message>
    <message>
        <source>The crank angle is not a number.</source>
        <translation>El ángulo de la manivela no es un número.</translation>
    </message>
    <message>
        <source>Chain %1</source>
        <translation>Cadena %1</translation>
    </message>
    <message>
        <source>%1: turning further would cross a type-II singularity (change of assembly mode).</source>
        <translation>%1: girar más cruzaría una singularidad de tipo II (cambio de modo de ensamble).</translation>
    </message>
    <message>
        <source>%1: the crank cannot turn there, no assembly mode is near the current one.</source>
        <translation>%1: la manivela no puede girar ahí, no hay modo de ensamble cerca del actual.</translation>
    </message>
    <message>
        <source>There is no assembly mode %1.</source>
        <translation>No existe el modo de ensamble %1.</translation>
    </message>
    <message>
        <source>The system had no solution.</source>
        <translation>El sistema no tuvo solución.</translation>
    </message>
    <message>
        <source>chain %1 is %2 %3 too far from its platform joint</source>
        <translation>la cadena %1 queda %2 %3 demasiado lejos de su articulación en la plataforma</translation>
    </message>
    <message>
        <source>chain %1 is %2 %3 too close to its platform joint</source>
        <translation>la cadena %1 queda %2 %3 demasiado cerca de su articulación en la plataforma</translation>
    </message>
    <message>
        <source>The system had no solution: %1.</source>
        <translation>El sistema no tuvo solución: %1.</translation>
    </message>
</context>
<context>
    <name>rrr::RobotScene</name>
    <message>
        <source>Crank (θ1, θ3, θ5)</source>
        <translation>Manivela (θ1, θ3, θ5)</translation>
    </message>
    <message>
        <source>Passive link (θ2, θ4, θ6)</source>
        <translation>Eslabón pasivo (θ2, θ4, θ6)</translation>
    </message>
    <message>
        <source>Platform</source>
        <translation>Plataforma</translation>
    </message>
    <message>
        <source>P and platform axis φ</source>
        <translation>P y eje de la plataforma φ</translation>
    </message>
    <message>
        <source>Other assembly modes</source>
        <translation>Otros modos de ensamble</translation>
    </message>
    <message>
        <source>Machine position</source>
        <translation>Posición de la máquina</translation>
    </message>
    <message>
        <source>Workspace at this φ</source>
        <translation>Espacio de trabajo con este φ</translation>
    </message>
    <message>
        <source>Trace of P</source>
        <translation>Trayectoria de P</translation>
    </message>
</context>
<context>
    <name>rrr::RobotView</name>
    <message>
        <source>Drag P to move the platform, the arrow tip to turn it, a crank tip to turn that crank.
Wheel: zoom · Shift+wheel: turn the platform · drag empty space: pan</source>
        <translation>Arrastre P para mover la plataforma, la punta de la flecha para girarla, la punta de una manivela para girar esa manivela.
Rueda: zoom · Mayús+rueda: girar la plataforma · arrastrar el fondo: desplazar</translation>
    </message>
</context>
<context>
    <name>rrr::studio::MainWindow</name>
    <message>
        <source>RRR Studio</source>
        <translation>RRR Studio</translation>
    </message>
    <message>
        <source>Inverse</source>
        <translation>Inverso</translation>
    </message>
    <message>
        <source>Direct</source>
        <translation>Directo</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Máquina</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Open robot…</source>
        <translation>&amp;Abrir robot…</translation>
    </message>
    <message>
        <source>Robot &amp;preset</source>
        <translation>Robot &amp;predefinido</translation>
    </message>
    <message>
        <source>&amp;Export image…</source>
        <translation>&amp;Exportar imagen…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Copy image</source>
        <translation>&amp;Copiar imagen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+C</source>
        <translation>Ctrl+Shift+C</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <source>&amp;Home pose</source>
        <translation>Posición de &amp;inicio</translation>
    </message>
    <message>
        <source>Ctrl+H</source>
        <translation>Ctrl+H</translation>
    </message>
    <message>
        <source>Home &amp;cranks</source>
        <translation>&amp;Manivelas de inicio</translation>
    </message>
    <message>
        <source>Ctrl+Shift+H</source>
        <translation>Ctrl+Shift+H</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Fit to robot</source>
        <translation>&amp;Ajustar al robot</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <source>&amp;Other assembly modes</source>
        <translation>&amp;Otros modos de ensamble</translation>
    </message>
    <message>
        <source>Ctrl+G</source>
        <translation>Ctrl+G</translation>
    </message>
    <message>
        <source>&amp;Trace of P</source>
        <translation>&amp;Trayectoria de P</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>&amp;Workspace at this φ</source>
        <translation>&amp;Espacio de trabajo con este φ</translation>
    </message>
    <message>
        <source>Ctrl+W</source>
        <translation>Ctrl+W</translation>
    </message>
    <message>
        <source>&amp;Grid</source>
        <translation>&amp;Cuadrícula</translation>
    </message>
    <message>
        <source>&amp;Legend</source>
        <translation>&amp;Leyenda</translation>
    </message>
    <message>
        <source>&amp;Clear trace</source>
        <translation>&amp;Borrar trayectoria</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Ay&amp;uda</translation>
    </message>
    <message>
        <source>&amp;About RRR Studio</source>
        <translation>&amp;Acerca de RRR Studio</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source> Robot: </source>
        <translation> Robot: </translation>
    </message>
    <message>
        <source>Robot preset</source>
        <translation>Robot predefinido</translation>
    </message>
    <message>
        <source>Open robot</source>
        <translation>Abrir robot</translation>
    </message>
    <message>
        <source>The robot cannot be assembled.</source>
        <translation>El robot no se puede ensamblar.</translation>
    </message>
    <message>
        <source>Cannot open the robot “%1”:
%2</source>
        <translation>No se puede abrir el robot «%1»:
%2</translation>
    </message>
    <message>
        <source>Robot files (*.json);;All files (*)</source>
        <translation>Archivos de robot (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Export image</source>
        <translation>Exportar imagen</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Imagen PNG (*.png);;Dibujo SVG (*.svg)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <source>Image copied to the clipboard</source>
        <translation>Imagen copiada al portapapeles</translation>
    </message>
    <message>
        <source>About RRR Studio</source>
        <translation>Acerca de RRR Studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;RRR Studio&lt;/h3&gt;&lt;p&gt;Kinematics of the planar 3-RRR parallel robot: inverse and direct position problems, working and assembly modes, singularities and workspace.&lt;/p&gt;&lt;p&gt;After the 2004 UNAM thesis “Análisis cinemático de un robot paralelo planar de tres grados de libertad tipo RRR”.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;RRR Studio&lt;/h3&gt;&lt;p&gt;Cinemática del robot paralelo planar 3-RRR: problemas de posición inverso y directo, modos de trabajo y de ensamble, singularidades y espacio de trabajo.&lt;/p&gt;&lt;p&gt;Basado en la tesis de la UNAM de 2004 «Análisis cinemático de un robot paralelo planar de tres grados de libertad tipo RRR».&lt;/p&gt;</translation>
    </message>
    <message>
        <source>P = (%1, %2) %3   θ_pot = %4°</source>
        <translation>P = (%1, %2) %3   θ_pot = %4°</translation>
    </message>
    <message>
        <source>Working mode %1   Assembly %2/%3</source>
        <translation>Modo de trabajo %1   Ensamble %2/%3</translation>
    </message>
    <message>
        <source>Singularity closeness: type I %1, type II %2</source>
        <translation>Cercanía a singularidad: tipo I %1, tipo II %2</translation>
    </message>
    <message>
        <source> — near a type-I singularity (chain %1)</source>
        <translation> — cerca de una singularidad de tipo I (cadena %1)</translation>
    </message>
    <message>
        <source> — near a type-II singularity</source>
        <translation> — cerca de una singularidad de tipo II</translation>
    </message>
</context>
<context>
    <name>rrr::studio::StudioArgs</name>
    <message>
        <source>%1 needs a value.</source>
        <translation>%1 necesita un valor.</translation>
    </message>
    <message>
        <source>Unknown argument “%1”.</source>
        <translation>Argumento desconocido «%1».</translation>
    </message>
    <message>
        <source>--robot needs a preset name or a file.</source>
        <translation>--robot necesita el nombre de un robot predefinido o un archivo.</translation>
    </message>
    <message>
        <source>--pose “%1”: expected three numbers X,Y,PHI (PHI in degrees).</source>
        <translation>--pose «%1»: se esperaban tres números X,Y,PHI (PHI en grados).</translation>
    </message>
    <message>
        <source>--cranks “%1”: expected three angles T1,T3,T5 in degrees.</source>
        <translation>--cranks «%1»: se esperaban tres ángulos T1,T3,T5 en grados.</translation>
    </message>
    <message>
        <source>--mode “%1”: expected three signs such as +-+.</source>
        <translation>--mode «%1»: se esperaban tres signos como +-+.</translation>
    </message>
    <message>
        <source>--screenshot “%1”: the file must end in .png or .svg.</source>
        <translation>--screenshot «%1»: el archivo debe terminar en .png o .svg.</translation>
    </message>
    <message>
        <source>--size “%1”: expected WIDTHxHEIGHT in pixels, each 16…16384.</source>
        <translation>--size «%1»: se esperaba ANCHOxALTO en píxeles, cada uno de 16…16384.</translation>
    </message>
    <message>
        <source>--lang “%1”: expected en or es.</source>
        <translation>--lang «%1»: se esperaba en o es.</translation>
    </message>
    <message>
        <source>Give either --pose or --cranks, not both.</source>
        <translation>Indique --pose o --cranks, no ambos.</translation>
    </message>
    <message>
        <source>--mode applies to --pose; the cranks fix the working mode themselves.</source>
        <translation>--mode se aplica a --pose; las manivelas fijan por sí mismas el modo de trabajo.</translation>
    </message>
    <message>
        <source>Usage: rrr-studio [--robot NAME|FILE] [--pose X,Y,PHI | --cranks T1,T3,T5] [--mode +++]
                  [--screenshot FILE.png|FILE.svg [--size WxH]] [--lang en|es]
  --robot R       preset (thesis, prototype) or robot file (.json)
  --pose X,Y,PHI  platform pose: P in robot units, PHI (θ_pot) in degrees
  --cranks T1,T3,T5  crank angles in degrees (direct solve)
  --mode M        working mode for --pose, e.g. +-+
  --screenshot F  render the robot view to F without showing a window, then exit
  --size WxH      size of the screenshot in pixels (default 1600x1000)
  --layers L      layers of the screenshot, e.g. grid,legend,ghosts,workspace,trace
  --lang L        language of the interface: en or es
</source>
        <translation>Uso: rrr-studio [--robot NOMBRE|ARCHIVO] [--pose X,Y,PHI | --cranks T1,T3,T5] [--mode +++]
                 [--screenshot ARCHIVO.png|ARCHIVO.svg [--size AxA]] [--lang en|es]
  --robot R       robot predefinido (thesis, prototype) o archivo de robot (.json)
  --pose X,Y,PHI  posición de la plataforma: P en unidades del robot, PHI (θ_pot) en grados
  --cranks T1,T3,T5  ángulos de las manivelas en grados (problema directo)
  --mode M        modo de trabajo para --pose, p. ej. +-+
  --screenshot F  dibuja la vista del robot en F sin mostrar ventana y termina
  --size AxA      tamaño de la captura en píxeles (1600x1000 si no se indica)
  --layers L      capas de la captura, p. ej. grid,legend,ghosts,workspace,trace (cuadrícula, leyenda, otros modos, espacio de trabajo, trayectoria)
  --lang L        idioma de la interfaz: en o es
</translation>
    </message>
    <message>
        <source>--layers: unknown layer “%1” (known: %2).</source>
        <translation>--layers: capa desconocida «%1» (conocidas: %2).</translation>
    </message>
</context>
</TS>