<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
<context>
    <name>QObject</name>
    <message>
        <source>Disconnected</source>
        <translation>Desconectada</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Conectando</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>En reposo</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>En marcha</translation>
    </message>
    <message>
        <source>Jog</source>
        <translation>Movimiento manual</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Alarm</source>
        <translation>Alarma</translation>
    </message>
    <message>
        <source>Door</source>
        <translation>Puerta</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Verificación</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Origen</translation>
    </message>
    <message>
        <source>Sleep</source>
        <translation>Suspendida</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Desconocido</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>cannot use the robot “%1”: %2</source>
        <translation>no se puede usar el robot «%1»: %2</translation>
    </message>
    <message>
        <source>cannot open the session “%1”: %2</source>
        <translation>no se puede abrir la sesión «%1»: %2</translation>
    </message>
    <message>
        <source>--video “%1”: its folder does not exist.</source>
        <translation>--video «%1»: su carpeta no existe.</translation>
    </message>
    <message>
        <source>--path: %1</source>
        <translation>--path: %1</translation>
    </message>
    <message>
        <source>Wrote %1: %2 frames, %3×%4 at %5 fps (%6 s of path), read back.</source>
        <translation>Se escribió %1: %2 cuadros, %3×%4 a %5 fps (%6 s de trayectoria), releído.</translation>
    </message>
    <message>
        <source>no MP4 writer opened “%1”; wrote Motion JPEG in “%2” instead.</source>
        <translation>ningún codificador MP4 abrió «%1»; se escribió Motion JPEG en «%2» en su lugar.</translation>
    </message>
    <message>
        <source>--tool: %1</source>
        <translation>--tool: %1</translation>
    </message>
    <message>
        <source>Camera: P = (%1, %2), φ = %3°; model − camera: Δx %4, Δy %5 %6, Δφ %7°</source>
        <translation>Cámara: P = (%1, %2), φ = %3°; modelo − cámara: Δx %4, Δy %5 %6, Δφ %7°</translation>
    </message>
</context>
<context>
    <name>rrr::CameraCalibrationDialog</name>
    <message>
        <source>Camera calibration</source>
        <translation>Calibración de la cámara</translation>
    </message>
    <message>
        <source>Print the ChArUco board (Print marker sheets…), fix it flat, and take 10 to 20 pictures with this camera at the size it measures with: the board tilted up to about 40° in different directions, covering the whole picture between them.</source>
        <translation>Imprima el tablero ChArUco (Imprimir hojas de marcadores…), fíjelo plano y tome de 10 a 20 fotos con esta cámara, al tamaño con el que mide: el tablero inclinado hasta unos 40° en distintas direcciones, cubriendo entre todas la imagen entera.</translation>
    </message>
    <message>
        <source>a folder of pictures of the board</source>
        <translation>una carpeta de fotos del tablero</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <source>Save camera frame</source>
        <translation>Guardar cuadro de la cámara</translation>
    </message>
    <message>
        <source>Save the Camera dock&apos;s latest frame into the folder as a PNG</source>
        <translation>Guardar en la carpeta, como PNG, el último cuadro del panel Cámara</translation>
    </message>
    <message>
        <source>Pictures:</source>
        <translation>Fotos:</translation>
    </message>
    <message>
        <source>Board:</source>
        <translation>Tablero:</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Calibrar</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Picture</source>
        <translation>Foto</translation>
    </message>
    <message>
        <source>Markers</source>
        <translation>Marcadores</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>Esquinas</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Write to setup file…</source>
        <translation>Escribir en el archivo de configuración…</translation>
    </message>
    <message>
        <source>Set the camera section of a setup file; its markers are kept</source>
        <translation>Fija la sección camera de un archivo de configuración; sus marcadores se conservan</translation>
    </message>
    <message>
        <source>Reload it in the Camera dock</source>
        <translation>Volver a cargarlo en el panel Cámara</translation>
    </message>
    <message>
        <source>Write the camera to a setup file</source>
        <translation>Escribir la cámara en un archivo de configuración</translation>
    </message>
    <message>
        <source>Camera setup (*.json);;All files (*)</source>
        <translation>Configuración de cámara (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Folder of ChArUco pictures</source>
        <translation>Carpeta de fotos ChArUco</translation>
    </message>
    <message>
        <source>The Camera dock has no frame to save; start it first.</source>
        <translation>El panel Cámara no tiene ningún cuadro que guardar; póngalo en marcha primero.</translation>
    </message>
    <message>
        <source>Cannot make the folder %1.</source>
        <translation>No se puede crear la carpeta %1.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>No se puede escribir %1.</translation>
    </message>
    <message>
        <source>Saved %1 (%2×%3 px); %4 pictures in the folder.</source>
        <translation>Guardado %1 (%2×%3 px); %4 fotos en la carpeta.</translation>
    </message>
    <message>
        <source>Reading the pictures…</source>
        <translation>Leyendo las fotos…</translation>
    </message>
    <message>
        <source>Reading picture %1 of %2…</source>
        <translation>Leyendo la foto %1 de %2…</translation>
    </message>
    <message>
        <source>Finding the board: %1 of %2…</source>
        <translation>Buscando el tablero: %1 de %2…</translation>
    </message>
    <message>
        <source>Solving for the camera…</source>
        <translation>Calculando la cámara…</translation>
    </message>
    <message>
        <source>used, %1 px RMS</source>
        <translation>usada, %1 px RMS</translation>
    </message>
    <message>
        <source>usable</source>
        <translation>utilizable</translation>
    </message>
    <message>
        <source>rejected: no board markers found</source>
        <translation>descartada: no se encontraron marcadores del tablero</translation>
    </message>
    <message>
        <source>rejected: %1 corners, %2 needed</source>
        <translation>descartada: %1 esquinas, se necesitan %2</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>descartada: %1</translation>
    </message>
    <message>
        <source>Cancelled; nothing was calibrated.</source>
        <translation>Cancelado; no se calibró nada.</translation>
    </message>
    <message>
        <source>Only %1 of %2 pictures show the board well enough (at least %3 corners); at least 3 are needed. Check the board (columns × rows, square, marker) or take more pictures.</source>
        <translation>Solo %1 de %2 fotos muestran el tablero lo bastante bien (al menos %3 esquinas); se necesitan al menos 3. Revise el tablero (columnas × filas, cuadro, marcador) o tome más fotos.</translation>
    </message>
    <message>
        <source>The reprojection error is %1 px (more than %2 px): the pictures do not match the board described. Check columns × rows, square and marker.</source>
        <translation>El error de reproyección es de %1 px (más de %2 px): las fotos no corresponden al tablero descrito. Revise columnas × filas, cuadro y marcador.</translation>
    </message>
    <message>
        <source>The calibration did not converge: take pictures from more directions, with the board tilted.</source>
        <translation>La calibración no convergió: tome fotos desde más direcciones, con el tablero inclinado.</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>No calibrada: %1</translation>
    </message>
    <message>
        <source>Reprojection error: %1 px RMS over %2 of %3 pictures.
Camera %4×%5 px: fx %6 ± %7, fy %8 ± %9, cx %10 ± %11, cy %12 ± %13 px.
Distortion: k1 %14, k2 %15, p1 %16, p2 %17, k3 %18.</source>
        <translation>Error de reproyección: %1 px RMS en %2 de %3 fotos.
Cámara de %4×%5 px: fx %6 ± %7, fy %8 ± %9, cx %10 ± %11, cy %12 ± %13 px.
Distorsión: k1 %14, k2 %15, p1 %16, p2 %17, k3 %18.</translation>
    </message>
    <message>
        <source>Calibrated. Write it to the setup file the Camera dock measures with.</source>
        <translation>Calibrada. Escríbala en el archivo de configuración con el que mide el panel Cámara.</translation>
    </message>
    <message>
        <source>Not written: %1</source>
        <translation>No escrito: %1</translation>
    </message>
    <message>
        <source>Wrote the camera into %1 and read it back; its markers are kept.</source>
        <translation>Se escribió la cámara en %1 y se volvió a leer; sus marcadores se conservan.</translation>
    </message>
    <message>
        <source>Wrote the camera into %1 and read it back. It has no markers yet: add base_markers and platform_markers (see the README) to measure with it.</source>
        <translation>Se escribió la cámara en %1 y se volvió a leer. Aún no tiene marcadores: añada base_markers y platform_markers (vea el README) para medir con él.</translation>
    </message>
    <message>
        <source>Not reloaded: %1</source>
        <translation>No se volvió a cargar: %1</translation>
    </message>
    <message>
        <source>The Camera dock measures with %1 now.</source>
        <translation>El panel Cámara mide ahora con %1.</translation>
    </message>
</context>
<context>
    <name>rrr::CameraCalibrationJob</name>
    <message>
        <source>A calibration is already running.</source>
        <translation>Ya hay una calibración en curso.</translation>
    </message>
    <message>
        <source>Choose the folder of ChArUco pictures first.</source>
        <translation>Elija primero la carpeta de fotos ChArUco.</translation>
    </message>
    <message>
        <source>cannot be read as an image</source>
        <translation>no se puede leer como imagen</translation>
    </message>
    <message>
        <source>is %1×%2 px, the first picture %3×%4</source>
        <translation>mide %1×%2 px, la primera foto %3×%4</translation>
    </message>
</context>
<context>
    <name>rrr::CameraFeed</name>
    <message>
        <source>Stop the camera before choosing another setup file.</source>
        <translation>Pare la cámara antes de elegir otro archivo de configuración.</translation>
    </message>
    <message>
        <source>Cannot use the camera setup “%1”:
%2</source>
        <translation>No se puede usar la configuración de cámara «%1»:
%2</translation>
    </message>
    <message>
        <source>The camera is already running.</source>
        <translation>La cámara ya está en marcha.</translation>
    </message>
    <message>
        <source>Choose a camera setup file first: it says where the markers are.</source>
        <translation>Elija primero un archivo de configuración de cámara: dice dónde están los marcadores.</translation>
    </message>
    <message>
        <source>%1 is still held by the stopped read, which has not returned for %2 s (is the device hung?)</source>
        <translation>%1 sigue ocupado por la lectura detenida, que no ha terminado en %2 s (¿está colgado el dispositivo?)</translation>
    </message>
</context>
<context>
    <name>rrr::CameraImageView</name>
    <message>
        <source>No frame: choose a setup and a source, then Start.</source>
        <translation>Sin imagen: elija una configuración y una fuente, luego Iniciar.</translation>
    </message>
</context>
<context>
    <name>rrr::CameraPanel</name>
    <message>
        <source>camera and markers (JSON)</source>
        <translation>cámara y marcadores (JSON)</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Elegir…</translation>
    </message>
    <message>
        <source>Setup:</source>
        <translation>Configuración:</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>Video file</source>
        <translation>Archivo de video</translation>
    </message>
    <message>
        <source>Image folder</source>
        <translation>Carpeta de imágenes</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Fuente:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <source>Location:</source>
        <translation>Ubicación:</translation>
    </message>
    <message>
        <source>Loop (files and folders)</source>
        <translation>Repetir (archivos y carpetas)</translation>
    </message>
    <message>
        <source>Start a video or folder again from its first frame at its end</source>
        <translation>Volver a empezar un video o una carpeta desde su primer cuadro al llegar al final</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Iniciar</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Parar</translation>
    </message>
    <message>
        <source>Set zero from camera</source>
        <translation>Fijar cero desde la cámara</translation>
    </message>
    <message>
        <source>Zero set from the camera: the machine is at %1°, %2°, %3°</source>
        <translation>Cero fijado desde la cámara: la máquina está en %1°, %2°, %3°</translation>
    </message>
    <message>
        <source>Set zero from camera failed: %1</source>
        <translation>Falló fijar cero desde la cámara: %1</translation>
    </message>
    <message>
        <source>0, 1, … or /dev/video0</source>
        <translation>0, 1, … o /dev/video0</translation>
    </message>
    <message>
        <source>a video file</source>
        <translation>un archivo de video</translation>
    </message>
    <message>
        <source>a folder of images</source>
        <translation>una carpeta de imágenes</translation>
    </message>
    <message>
        <source>Camera setup</source>
        <translation>Configuración de cámara</translation>
    </message>
    <message>
        <source>Camera setup (*.json);;All files (*)</source>
        <translation>Configuración de cámara (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)</source>
        <translation>Videos (*.avi *.mp4 *.mkv *.mov *.webm);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>There is no machine.</source>
        <translation>No hay máquina.</translation>
    </message>
    <message>
        <source>Setting zero from the camera…</source>
        <translation>Fijando cero desde la cámara…</translation>
    </message>
    <message>
        <source>Set zero from camera refused: %1</source>
        <translation>Fijar cero desde la cámara rechazado: %1</translation>
    </message>
    <message>
        <source>Measured pose: —</source>
        <translation>Pose medida: —</translation>
    </message>
    <message>
        <source>Measured pose: x = %1, y = %2, φ = %3</source>
        <translation>Pose medida: x = %1, y = %2, φ = %3</translation>
    </message>
    <message>
        <source>Error estimate: corners RMS %1 (%2 px), largest %3; σ x %4, y %5, φ %6°</source>
        <translation>Error estimado: esquinas RMS %1 (%2 px), máximo %3; σ x %4, y %5, φ %6°</translation>
    </message>
    <message>
        <source>Measured pose: — (not measured in this frame)</source>
        <translation>Pose medida: — (no medida en este cuadro)</translation>
    </message>
    <message>
        <source>Frame %1: %2 frames/s measured, %3 skipped by the display</source>
        <translation>Cuadro %1: %2 cuadros/s medidos, %3 omitidos por la pantalla</translation>
    </message>
    <message>
        <source>Choose a camera setup file first</source>
        <translation>Elija primero un archivo de configuración de cámara</translation>
    </message>
    <message>
        <source>Not started.</source>
        <translation>Sin iniciar.</translation>
    </message>
    <message>
        <source>Choose a setup file, then a source.</source>
        <translation>Elija un archivo de configuración y luego una fuente.</translation>
    </message>
    <message>
        <source>Opening the source…</source>
        <translation>Abriendo la fuente…</translation>
    </message>
    <message>
        <source>Running: %1.</source>
        <translation>En marcha: %1.</translation>
    </message>
    <message>
        <source>Paused: %1.</source>
        <translation>En pausa: %1.</translation>
    </message>
    <message>
        <source>Stopped.</source>
        <translation>Parada.</translation>
    </message>
    <message>
        <source>Ended: %1.</source>
        <translation>Terminada: %1.</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Falló: %1</translation>
    </message>
    <message>
        <source>All markers seen.</source>
        <translation>Se ven todos los marcadores.</translation>
    </message>
    <message>
        <source>base %1</source>
        <translation>base %1</translation>
    </message>
    <message>
        <source>platform %1</source>
        <translation>plataforma %1</translation>
    </message>
    <message>
        <source>Markers not seen: %1.</source>
        <translation>Marcadores no vistos: %1.</translation>
    </message>
    <message>
        <source>Not now: %1</source>
        <translation>Ahora no: %1</translation>
    </message>
    <message>
        <source>Solve the averaged pose in the model&apos;s working mode (%1) and declare those cranks the machine&apos;s present position</source>
        <translation>Resolver la pose promediada en el modo de trabajo del modelo (%1) y declarar esas manivelas la posición actual de la máquina</translation>
    </message>
    <message>
        <source>Calibrate camera…</source>
        <translation>Calibrar cámara…</translation>
    </message>
    <message>
        <source>Print marker sheets…</source>
        <translation>Imprimir hojas de marcadores…</translation>
    </message>
    <message>
        <source>Calibrate robot…</source>
        <translation>Calibrar robot…</translation>
    </message>
    <message>
        <source>Identify the robot&apos;s real geometry from camera samples (Tools → Calibrate robot…)</source>
        <translation>Identificar la geometría real del robot a partir de muestras de la cámara (Herramientas → Calibrar robot…)</translation>
    </message>
    <message>
        <source>Waiting for the stopped read of this source to return (at most %1 s)…</source>
        <translation>Esperando a que vuelva la lectura detenida de esta fuente (a lo sumo %1 s)…</translation>
    </message>
    <message>
        <source> frames</source>
        <translation> cuadros</translation>
    </message>
    <message>
        <source>While the machine stands still, the pose is averaged over this many of the latest frames; Set zero from camera and calibration samples use the average</source>
        <translation>Mientras la máquina está quieta, la pose se promedia sobre este número de los últimos cuadros; Fijar cero desde la cámara y las muestras de calibración usan el promedio</translation>
    </message>
    <message>
        <source>Average:</source>
        <translation>Promedio:</translation>
    </message>
    <message>
        <source>Averaged pose: — (no measured frame since the machine last moved)</source>
        <translation>Pose promediada: — (ningún cuadro medido desde que la máquina se movió)</translation>
    </message>
    <message>
        <source>Averaged over %1 of %2 frames while the machine stands still: x = %3, y = %4, φ = %5; σ x %6, y %7, φ %8°</source>
        <translation>Promediada sobre %1 de %2 cuadros con la máquina quieta: x = %3, y = %4, φ = %5; σ x %6, y %7, φ %8°</translation>
    </message>
</context>
<context>
    <name>rrr::CameraSnapshot</name>
    <message>
        <source>Cannot use the camera setup “%1”: %2</source>
        <translation>No se puede usar la configuración de cámara «%1»: %2</translation>
    </message>
    <message>
        <source>The camera image “%1” is not a file.</source>
        <translation>La imagen de cámara «%1» no es un archivo.</translation>
    </message>
    <message>
        <source>The camera image “%1” cannot be read as an image.</source>
        <translation>La imagen de cámara «%1» no se puede leer como imagen.</translation>
    </message>
    <message>
        <source>The camera image “%1”: %2</source>
        <translation>La imagen de cámara «%1»: %2</translation>
    </message>
</context>
<context>
    <name>rrr::CameraWorker</name>
    <message>
        <source>the camera stopped: %1</source>
        <translation>la cámara se detuvo: %1</translation>
    </message>
</context>
<context>
    <name>rrr::CameraZero</name>
    <message>
        <source>(%1, %2, %3°)</source>
        <translation>(%1, %2, %3°)</translation>
    </message>
    <message>
        <source>the measured pose %1 is out of reach in working mode %2</source>
        <translation>la pose medida %1 está fuera de alcance en el modo de trabajo %2</translation>
    </message>
    <message>
        <source>: B%1 lies %2 beyond the reach of chain %1</source>
        <translation>: B%1 queda %2 más allá del alcance de la cadena %1</translation>
    </message>
    <message>
        <source>: B%1 lies %2 too close to A%1 for chain %1</source>
        <translation>: B%1 queda %2 demasiado cerca de A%1 para la cadena %1</translation>
    </message>
    <message>
        <source>the measured pose %1 cannot be solved</source>
        <translation>la pose medida %1 no se puede resolver</translation>
    </message>
    <message>
        <source>connect a machine first</source>
        <translation>conecte primero una máquina</translation>
    </message>
    <message>
        <source>the latest frame has no measurement (see the camera&apos;s status)</source>
        <translation>el último cuadro no tiene medida (vea el estado de la cámara)</translation>
    </message>
    <message>
        <source>there is no camera measurement: start the camera</source>
        <translation>no hay medida de la cámara: inicie la cámara</translation>
    </message>
    <message>
        <source>the measurement is older than %1 s</source>
        <translation>la medida tiene más de %1 s</translation>
    </message>
</context>
<context>
    <name>rrr::CharucoBoardFields</name>
    <message>
        <source>Squares across</source>
        <translation>Cuadros a lo ancho</translation>
    </message>
    <message>
        <source>Squares down</source>
        <translation>Cuadros a lo alto</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Side of a square, as printed (measure it)</source>
        <translation>Lado de un cuadro, tal como salió impreso (mídalo)</translation>
    </message>
    <message>
        <source>Side of a marker&apos;s black square, as printed</source>
        <translation>Lado del cuadro negro de un marcador, tal como salió impreso</translation>
    </message>
    <message>
        <source>squares of</source>
        <translation>cuadros de</translation>
    </message>
    <message>
        <source>marker</source>
        <translation>marcador</translation>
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
        <source>Home cranks</source>
        <translation>Manivelas de inicio</translation>
    </message>
    <message>
        <source>The thesis&apos;s start cranks: 9°, 115°, 235°</source>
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
        <source>θ%1: passive link E%1 of chain %2</source>
        <translation>θ%1: eslabón pasivo E%1 de la cadena %2</translation>
    </message>
    <message>
        <source>Assembly modes</source>
        <translation>Modos de ensamble</translation>
    </message>
    <message>
        <source>Every platform pose that closes with these cranks; pick one to draw it</source>
        <translation>Todas las poses de la plataforma que cierran con estas manivelas; elija una para dibujarla</translation>
    </message>
    <message>
        <source>near a singularity</source>
        <translation>cerca de una singularidad</translation>
    </message>
    <message>
        <source>X&lt;sub&gt;pot&lt;/sub&gt;</source>
        <translation>X&lt;sub&gt;pot&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Y&lt;sub&gt;pot&lt;/sub&gt;</source>
        <translation>Y&lt;sub&gt;pot&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>θ&lt;sub&gt;pot&lt;/sub&gt;</source>
        <translation>θ&lt;sub&gt;pot&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>%1.  X %2  Y %3  θpot %4  (%5)</source>
        <translation>%1.  X %2  Y %3  θpot %4  (%5)</translation>
    </message>
    <message>
        <source>Greyed below: the previous solution, kept.</source>
        <translation>En gris abajo: la solución anterior, que se conserva.</translation>
    </message>
</context>
<context>
    <name>rrr::DocumentHistory</name>
    <message>
        <source>Edit geometry</source>
        <translation>Editar geometría</translation>
    </message>
    <message>
        <source>Move platform</source>
        <translation>Mover la plataforma</translation>
    </message>
    <message>
        <source>Change working mode</source>
        <translation>Cambiar modo de trabajo</translation>
    </message>
    <message>
        <source>Turn cranks</source>
        <translation>Girar manivelas</translation>
    </message>
    <message>
        <source>Choose assembly mode</source>
        <translation>Elegir modo de ensamble</translation>
    </message>
    <message>
        <source>Edit path</source>
        <translation>Editar trayectoria</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Cambio</translation>
    </message>
    <message>
        <source>Choose tool point</source>
        <translation>Elegir punto de herramienta</translation>
    </message>
    <message>
        <source>Edit named poses</source>
        <translation>Editar poses con nombre</translation>
    </message>
    <message>
        <source>Place drawing</source>
        <translation>Colocar dibujo</translation>
    </message>
</context>
<context>
    <name>rrr::EmergencyStop</name>
    <message>
        <source>E-STOP latched</source>
        <translation>PARO ENCLAVADO</translation>
    </message>
    <message>
        <source>E-STOP (Esc)</source>
        <translation>PARO DE EMERGENCIA (Esc)</translation>
    </message>
    <message>
        <source>The E-stop is latched: every motion is refused until Clear E-stop (Machine panel)</source>
        <translation>El paro de emergencia está enclavado: se rechaza todo movimiento hasta Liberar paro (panel Máquina)</translation>
    </message>
    <message>
        <source>Emergency stop (Esc, from anywhere): stop the machine and latch until cleared</source>
        <translation>Paro de emergencia (Esc, desde cualquier sitio): detiene la máquina y queda enclavado hasta liberarlo</translation>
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
        <translation>Pie de figura con robot, pose y ángulos</translation>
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
    <name>rrr::FeedPoseCamera</name>
    <message>
        <source>the camera was closed</source>
        <translation>la cámara se cerró</translation>
    </message>
    <message>
        <source>the camera is not running: start it in the Camera dock</source>
        <translation>la cámara no está en marcha: póngala en marcha en el panel Cámara</translation>
    </message>
    <message>
        <source>the camera is stopped: start it in the Camera dock</source>
        <translation>la cámara está detenida: póngala en marcha en el panel Cámara</translation>
    </message>
    <message>
        <source>the camera source has ended (%1)</source>
        <translation>la fuente de la cámara terminó (%1)</translation>
    </message>
    <message>
        <source>the camera failed: %1</source>
        <translation>la cámara falló: %1</translation>
    </message>
    <message>
        <source>no frame from the camera in %1 s</source>
        <translation>ningún cuadro de la cámara en %1 s</translation>
    </message>
    <message>
        <source> (it is paused)</source>
        <translation> (está en pausa)</translation>
    </message>
    <message>
        <source>only %1 of the %2 frames to average came from the camera in %3 s</source>
        <translation>solo %1 de los %2 cuadros por promediar llegaron de la cámara en %3 s</translation>
    </message>
</context>
<context>
    <name>rrr::GeometryPanel</name>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Unidades</translation>
    </message>
    <message>
        <source>Chains</source>
        <translation>Cadenas</translation>
    </message>
    <message>
        <source>A x</source>
        <translation>A x</translation>
    </message>
    <message>
        <source>A y</source>
        <translation>A y</translation>
    </message>
    <message>
        <source>Crank</source>
        <translation>Manivela</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Eslabón</translation>
    </message>
    <message>
        <source>Chain %1</source>
        <translation>Cadena %1</translation>
    </message>
    <message>
        <source>Platform joints (platform frame, from P)</source>
        <translation>Articulaciones de la plataforma (ejes de la plataforma, desde P)</translation>
    </message>
    <message>
        <source>b x</source>
        <translation>b x</translation>
    </message>
    <message>
        <source>b y</source>
        <translation>b y</translation>
    </message>
    <message>
        <source>b%1</source>
        <translation>b%1</translation>
    </message>
    <message>
        <source>Equilateral</source>
        <translation>Equilátera</translation>
    </message>
    <message>
        <source>Replace the platform with an equilateral triangle of this side</source>
        <translation>Sustituir la plataforma por un triángulo equilátero de este lado</translation>
    </message>
    <message>
        <source>P at the centroid</source>
        <translation>P en el centroide</translation>
    </message>
    <message>
        <source>P at b1</source>
        <translation>P en b1</translation>
    </message>
    <message>
        <source>side</source>
        <translation>lado</translation>
    </message>
    <message>
        <source>Drag base joints in the view</source>
        <translation>Arrastrar las articulaciones de la base en la vista</translation>
    </message>
    <message>
        <source>Use it at its home pose</source>
        <translation>Usarlo en su pose de inicio</translation>
    </message>
    <message>
        <source>The robot cannot be assembled.</source>
        <translation>El robot no se puede ensamblar.</translation>
    </message>
    <message>
        <source>Chain %1 crank</source>
        <translation>Manivela de la cadena %1</translation>
    </message>
    <message>
        <source>Chain %1 link</source>
        <translation>Eslabón de la cadena %1</translation>
    </message>
    <message>
        <source>A%1</source>
        <translation>A%1</translation>
    </message>
    <message>
        <source>Ground joints</source>
        <translation>Articulaciones fijas</translation>
    </message>
    <message>
        <source>Platform joints</source>
        <translation>Articulaciones de la plataforma</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1: %2 is out of range; the field takes %3 to %4.</source>
        <translation>%1: %2 está fuera de rango; el campo admite de %3 a %4.</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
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
    <name>rrr::InkExport</name>
    <message>
        <source>There is no ink to export: nothing was drawn with the pen down.</source>
        <translation>No hay tinta que exportar: no se dibujó nada con la pluma abajo.</translation>
    </message>
    <message>
        <source>Cannot write “%1”: %2</source>
        <translation>No se puede escribir «%1»: %2</translation>
    </message>
    <message>
        <source>“%1” does not read back as written.</source>
        <translation>«%1» no se lee igual que se escribió.</translation>
    </message>
    <message>
        <source>The resolution %1 dpi is out of range (%2 to %3).</source>
        <translation>La resolución de %1 ppp está fuera de rango (%2 a %3).</translation>
    </message>
    <message>
        <source>The drawing is too large for an image at %1 dpi.</source>
        <translation>El dibujo es demasiado grande para una imagen a %1 ppp.</translation>
    </message>
    <message>
        <source>Cannot write “%1”.</source>
        <translation>No se puede escribir «%1».</translation>
    </message>
    <message>
        <source>“%1” does not read back as the drawing: %2</source>
        <translation>«%1» no se lee igual que el dibujo: %2</translation>
    </message>
</context>
<context>
    <name>rrr::InversePanel</name>
    <message>
        <source>Platform pose</source>
        <translation>Pose de la plataforma</translation>
    </message>
    <message>
        <source>Platform angle: direction from platform point 3 to P, from +x, counter-clockwise</source>
        <translation>Ángulo de la plataforma: dirección del punto 3 de la plataforma a P, desde +x, en sentido antihorario</translation>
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
        <source>Home pose</source>
        <translation>Pose de inicio</translation>
    </message>
    <message>
        <source>The thesis&apos;s start pose: X = 0, Y = 1000, θ = 150° (scaled to the robot)</source>
        <translation>Pose inicial de la tesis: X = 0, Y = 1000, θ = 150° (a la escala del robot)</translation>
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
    <message>
        <source>X&lt;sub&gt;pot&lt;/sub&gt;</source>
        <translation>X&lt;sub&gt;pot&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>Y&lt;sub&gt;pot&lt;/sub&gt;</source>
        <translation>Y&lt;sub&gt;pot&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>θ&lt;sub&gt;pot&lt;/sub&gt;</source>
        <translation>θ&lt;sub&gt;pot&lt;/sub&gt;</translation>
    </message>
    <message>
        <source>The platform point the pose is given for: P, or a tool point of the robot file (e.g. the pen); paths and the ink follow it too</source>
        <translation>El punto de la plataforma al que se refiere la pose: P, o un punto de herramienta del archivo del robot (p. ej. la pluma); las trayectorias y la tinta también lo siguen</translation>
    </message>
    <message>
        <source>Tool point</source>
        <translation>Punto de herramienta</translation>
    </message>
    <message>
        <source>P (reference point)</source>
        <translation>P (punto de referencia)</translation>
    </message>
    <message>
        <source>the operation point P</source>
        <translation>el punto de operación P</translation>
    </message>
    <message>
        <source>the tool point %1</source>
        <translation>el punto de herramienta %1</translation>
    </message>
    <message>
        <source>X of %1</source>
        <translation>X de %1</translation>
    </message>
    <message>
        <source>Y of %1</source>
        <translation>Y de %1</translation>
    </message>
</context>
<context>
    <name>rrr::MachineConsole</name>
    <message>
        <source>Connections</source>
        <translation>Conexiones</translation>
    </message>
    <message>
        <source>Lines sent</source>
        <translation>Líneas enviadas</translation>
    </message>
    <message>
        <source>Lines received</source>
        <translation>Líneas recibidas</translation>
    </message>
    <message>
        <source>State changes</source>
        <translation>Cambios de estado</translation>
    </message>
    <message>
        <source>Refusals</source>
        <translation>Rechazos</translation>
    </message>
    <message>
        <source>E-stops</source>
        <translation>Paros de emergencia</translation>
    </message>
    <message>
        <source>Clears</source>
        <translation>Liberaciones</translation>
    </message>
    <message>
        <source>Aborts</source>
        <translation>Interrupciones</translation>
    </message>
    <message>
        <source>Outcomes</source>
        <translation>Resultados</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Mensajes</translation>
    </message>
    <message>
        <source>Errors</source>
        <translation>Errores</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Mostrar</translation>
    </message>
    <message>
        <source>Which kinds of event the console shows</source>
        <translation>Qué tipos de evento muestra la consola</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>Copiar</translation>
    </message>
    <message>
        <source>Copy the lines shown, with their dates, to the clipboard</source>
        <translation>Copiar al portapapeles las líneas mostradas, con sus fechas</translation>
    </message>
    <message>
        <source>Not written to a file.</source>
        <translation>No se escribe en ningún archivo.</translation>
    </message>
    <message>
        <source>The log file cannot be written: %1. The machine goes on; the console still shows every event.</source>
        <translation>No se puede escribir el archivo de registro: %1. La máquina sigue; la consola sigue mostrando cada evento.</translation>
    </message>
    <message>
        <source>Also written to %1</source>
        <translation>También se escribe en %1</translation>
    </message>
</context>
<context>
    <name>rrr::MachineMotorDialog</name>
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
    <name>rrr::MachinePanel</name>
    <message>
        <source>Cannot read the controller&apos;s settings: %1</source>
        <translation>No se pueden leer los ajustes del controlador: %1</translation>
    </message>
    <message>
        <source>steps per crank degree</source>
        <translation>pasos por grado de manivela</translation>
    </message>
    <message>
        <source>maximum rate [°/min]</source>
        <translation>velocidad máxima [°/min]</translation>
    </message>
    <message>
        <source>acceleration [°/s²]</source>
        <translation>aceleración [°/s²]</translation>
    </message>
    <message>
        <source>travel [°]</source>
        <translation>recorrido [°]</translation>
    </message>
    <message>
        <source>(not reported)</source>
        <translation>(no informado)</translation>
    </message>
    <message>
        <source>$%1  M%2 %3:  %4 → %5%6</source>
        <translation>$%1  M%2 %3:  %4 → %5%6</translation>
    </message>
    <message>
        <source>   (changes)</source>
        <translation>   (cambia)</translation>
    </message>
    <message>
        <source>Configure the controller</source>
        <translation>Configurar el controlador</translation>
    </message>
    <message>
        <source>Configure writes the motor settings into the controller&apos;s stored settings:</source>
        <translation>Configurar escribe los ajustes de los motores en los ajustes guardados del controlador:</translation>
    </message>
    <message>
        <source>Write them</source>
        <translation>Escribirlos</translation>
    </message>
    <message>
        <source>Run the controller&apos;s homing cycle ($H) to its limit switches; a machine without switches cannot home</source>
        <translation>Ejecutar el ciclo de búsqueda de origen del controlador ($H) hasta sus finales de carrera; una máquina sin finales de carrera no puede hacerlo</translation>
    </message>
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
        <translation>Ir a la pose del modelo</translation>
    </message>
    <message>
        <source>Follow the model</source>
        <translation>Seguir al modelo</translation>
    </message>
    <message>
        <source>Declare the machine to be at the cranks shown by the model now</source>
        <translation>Declarar que la máquina está ahora en las manivelas que muestra el modelo</translation>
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
        <source>Homing cycle</source>
        <translation>Ciclo de búsqueda de origen</translation>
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
    <message>
        <source>Pins…</source>
        <translation>Pines…</translation>
    </message>
    <message>
        <source>Pins refused: %1</source>
        <translation>Pines rechazados: %1</translation>
    </message>
    <message>
        <source>Clear E-stop</source>
        <translation>Liberar paro</translation>
    </message>
    <message>
        <source>Allow motion again once the machine is safe</source>
        <translation>Permitir de nuevo el movimiento cuando la máquina esté segura</translation>
    </message>
    <message>
        <source>Declare the machine to be at the thesis home cranks (9°, 115°, 235°)</source>
        <translation>Declarar que la máquina está en las manivelas de inicio de la tesis (9°, 115°, 235°)</translation>
    </message>
    <message>
        <source>Configure</source>
        <translation>Configurar</translation>
    </message>
    <message>
        <source>Configure the controller: write $100..$132 from the motor settings</source>
        <translation>Configurar el controlador: escribir $100..$132 a partir de los ajustes de los motores</translation>
    </message>
    <message>
        <source>Emergency stop: motion stopped. Press Clear E-stop when the machine is safe.</source>
        <translation>Paro de emergencia: movimiento detenido. Pulse Liberar paro cuando la máquina esté segura.</translation>
    </message>
    <message>
        <source>%1 — E-STOP (drive: %2)</source>
        <translation>%1 — PARO DE EMERGENCIA (accionamiento: %2)</translation>
    </message>
    <message>
        <source>Set zero: model</source>
        <translation>Fijar cero: modelo</translation>
    </message>
    <message>
        <source>Set zero: home cranks</source>
        <translation>Fijar cero: manivelas de inicio</translation>
    </message>
    <message>
        <source>Set zero failed: %1</source>
        <translation>Fijar cero falló: %1</translation>
    </message>
    <message>
        <source>Zero set: the machine is at %1°, %2°, %3°</source>
        <translation>Cero fijado: la máquina está en %1°, %2°, %3°</translation>
    </message>
    <message>
        <source>The controller did not confirm the E-stop (%1): switch the motor power off</source>
        <translation>El controlador no confirmó el paro de emergencia (%1): corte la alimentación de los motores</translation>
    </message>
    <message>
        <source>Not zeroed: the position is unknown. Set zero or home before absolute moves.</source>
        <translation>Sin cero: la posición es desconocida. Fije el cero o vaya a origen antes de movimientos absolutos.</translation>
    </message>
    <message>
        <source>the E-stop is latched: press Clear E-stop when the machine is safe</source>
        <translation>el paro de emergencia está activo: pulse Liberar paro cuando la máquina esté segura</translation>
    </message>
    <message>
        <source>%1 refused: %2</source>
        <translation>Se rechazó «%1»: %2</translation>
    </message>
    <message>
        <source>Jog</source>
        <translation>Movimiento manual</translation>
    </message>
    <message>
        <source>Platform jog</source>
        <translation>Movimiento de la plataforma</translation>
    </message>
    <message>
        <source>Set zero</source>
        <translation>Fijar cero</translation>
    </message>
    <message>
        <source>Motion stopped: %1</source>
        <translation>Movimiento detenido: %1</translation>
    </message>
    <message>
        <source>Keep DTR</source>
        <translation>Mantener DTR</translation>
    </message>
    <message>
        <source>Keep DTR up when the port closes, so that an Arduino does not reboot (and lose its position) on every reconnect; the first connection after plugging in still reboots it</source>
        <translation>Mantener DTR activo al cerrar el puerto, para que un Arduino no se reinicie (y pierda su posición) en cada reconexión; la primera conexión tras enchufarlo todavía lo reinicia</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>After each pen down (M3) or up (M5) the motion waits this long for the pen&apos;s electromagnet to settle (0 to 5 s; the next connection uses it)</source>
        <translation>Tras cada bajada (M3) o subida (M5) de la pluma, el movimiento espera este tiempo a que se asiente el electroimán de la pluma (0 a 5 s; se usa en la próxima conexión)</translation>
    </message>
    <message>
        <source>Pen settle</source>
        <translation>Asentamiento de la pluma</translation>
    </message>
    <message>
        <source>Start afresh</source>
        <translation>Empezar de nuevo</translation>
    </message>
    <message>
        <source>The simulated machine keeps its position, zero and E-stop latch between sessions, like a powered controller; this starts it afresh at the home cranks, zeroed</source>
        <translation>La máquina simulada conserva su posición, su cero y el paro de emergencia entre sesiones, como un controlador encendido; esto la hace empezar de nuevo en las manivelas de origen, con el cero fijado</translation>
    </message>
    <message>
        <source>Controls</source>
        <translation>Controles</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>Consola</translation>
    </message>
    <message>
        <source>Moves the platform in the current working mode</source>
        <translation>Mueve la plataforma en el modo de trabajo actual</translation>
    </message>
</context>
<context>
    <name>rrr::MachineParportDialog</name>
    <message>
        <source>Parallel port pins</source>
        <translation>Pines del puerto paralelo</translation>
    </message>
    <message>
        <source>Step / direction (L297-style controller)</source>
        <translation>Paso / dirección (controlador tipo L297)</translation>
    </message>
    <message>
        <source>Direct phases, full step</source>
        <translation>Fases directas, paso completo</translation>
    </message>
    <message>
        <source>Direct phases, half step</source>
        <translation>Fases directas, medio paso</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Paso</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Dirección</translation>
    </message>
    <message>
        <source>Phases A1 A2 B1 B2</source>
        <translation>Fases A1 A2 B1 B2</translation>
    </message>
    <message>
        <source>M%1</source>
        <translation>M%1</translation>
    </message>
    <message>
        <source>Four pins: coil A ends, coil B ends, e.g. D0 D1 D2 D3</source>
        <translation>Cuatro pines: extremos de la bobina A, extremos de la bobina B, p. ej. D0 D1 D2 D3</translation>
    </message>
    <message>
        <source>Pins: D0–D7 (pins 2–9), C0–C3 (pins 1, 14, 16, 17); &apos;!&apos; inverts.</source>
        <translation>Pines: D0–D7 (pines 2–9), C0–C3 (pines 1, 14, 16, 17); &apos;!&apos; invierte.</translation>
    </message>
    <message>
        <source>Step length</source>
        <translation>Duración del paso</translation>
    </message>
    <message>
        <source>Step space</source>
        <translation>Espacio entre pasos</translation>
    </message>
    <message>
        <source>Direction setup</source>
        <translation>Preparación de la dirección</translation>
    </message>
    <message>
        <source>Direction hold</source>
        <translation>Retención de la dirección</translation>
    </message>
    <message>
        <source> ns</source>
        <translation> ns</translation>
    </message>
    <message>
        <source>Real-time priority (SCHED_FIFO) when permitted</source>
        <translation>Prioridad de tiempo real (SCHED_FIFO) si se permite</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a pin (D0–D7 or C0–C3, &apos;!&apos; to invert)</source>
        <translation>%1: &apos;%2&apos; no es un pin (D0–D7 o C0–C3, &apos;!&apos; para invertir)</translation>
    </message>
    <message>
        <source>M%1 step</source>
        <translation>M%1 paso</translation>
    </message>
    <message>
        <source>M%1 direction</source>
        <translation>M%1 dirección</translation>
    </message>
    <message>
        <source>M%1 phases: four pins expected, got %2</source>
        <translation>M%1 fases: se esperaban cuatro pines, se recibieron %2</translation>
    </message>
    <message>
        <source>M%1 phases: &apos;%2&apos; is not a pin</source>
        <translation>M%1 fases: &apos;%2&apos; no es un pin</translation>
    </message>
    <message>
        <source>Pen</source>
        <translation>Pluma</translation>
    </message>
    <message>
        <source>None (runs work no pen)</source>
        <translation>Ninguno (las ejecuciones no mueven la pluma)</translation>
    </message>
    <message>
        <source>D%1 (pin %2)</source>
        <translation>D%1 (pin %2)</translation>
    </message>
    <message>
        <source>C%1 (pin %2)</source>
        <translation>C%1 (pin %2)</translation>
    </message>
    <message>
        <source>The output wired to the pen&apos;s electromagnet driver: a data or a control pin</source>
        <translation>La salida conectada al controlador del electroimán de la pluma: un pin de datos o de control</translation>
    </message>
    <message>
        <source>Inverted (low = pen down)</source>
        <translation>Invertido (bajo = pluma abajo)</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>How long the machine stands still after the pen moved, before motion resumes</source>
        <translation>Cuánto tiempo queda quieta la máquina después de mover la pluma, antes de reanudar el movimiento</translation>
    </message>
    <message>
        <source>Pen pin</source>
        <translation>Pin de la pluma</translation>
    </message>
    <message>
        <source>Settle delay</source>
        <translation>Espera de asentamiento</translation>
    </message>
</context>
<context>
    <name>rrr::ManualWindow</name>
    <message>
        <source>RRR Studio — User manual</source>
        <translation>RRR Studio — Manual de usuario</translation>
    </message>
</context>
<context>
    <name>rrr::MapLayer</name>
    <message>
        <source>Closeness to the nearer singularity</source>
        <translation>Cercanía a la singularidad más próxima</translation>
    </message>
    <message>
        <source>Dexterity (inverse condition number)</source>
        <translation>Destreza (inverso del número de condición)</translation>
    </message>
    <message>
        <source>Reachable platform angles (°)</source>
        <translation>Ángulos alcanzables de la plataforma (°)</translation>
    </message>
    <message>
        <source>Working modes away from singularities</source>
        <translation>Modos de trabajo lejos de singularidades</translation>
    </message>
    <message>
        <source>at φ = %1°</source>
        <translation>con φ = %1°</translation>
    </message>
    <message>
        <source>, mode %1</source>
        <translation>, modo %1</translation>
    </message>
    <message>
        <source>type II singularity</source>
        <translation>singularidad de tipo II</translation>
    </message>
    <message>
        <source>scale: this map&apos;s range</source>
        <translation>escala: el intervalo de este mapa</translation>
    </message>
</context>
<context>
    <name>rrr::MapPanel</name>
    <message>
        <source>Singularity closeness</source>
        <translation>Cercanía a singularidad</translation>
    </message>
    <message>
        <source>Dexterity</source>
        <translation>Destreza</translation>
    </message>
    <message>
        <source>Working modes</source>
        <translation>Modos de trabajo</translation>
    </message>
    <message>
        <source>Orientation workspace</source>
        <translation>Espacio de orientaciones</translation>
    </message>
    <message>
        <source>At the platform angle and working mode shown; the orientation workspace covers every angle</source>
        <translation>Con el ángulo de la plataforma y el modo de trabajo mostrados; el espacio de orientaciones cubre todos los ángulos</translation>
    </message>
    <message>
        <source>Cells along the longer side of the workspace</source>
        <translation>Celdas a lo largo del lado mayor del espacio de trabajo</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>Mapa</translation>
    </message>
    <message>
        <source>Resolution</source>
        <translation>Resolución</translation>
    </message>
    <message>
        <source>Compute</source>
        <translation>Calcular</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Show in the view</source>
        <translation>Mostrar en la vista</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>Exportar PNG…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Exportar CSV…</translation>
    </message>
    <message>
        <source>The robot changed: compute the map again.</source>
        <translation>El robot cambió: vuelva a calcular el mapa.</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Calculando…</translation>
    </message>
    <message>
        <source>%1 × %2 cells; reachable area %3</source>
        <translation>%1 × %2 celdas; área alcanzable %3</translation>
    </message>
    <message>
        <source>; dexterous (every φ) area %1</source>
        <translation>; área diestra (todo φ) %1</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>No map: %1</source>
        <translation>Sin mapa: %1</translation>
    </message>
    <message>
        <source>There is no map to export.</source>
        <translation>No hay mapa que exportar.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>No se puede escribir %1.</translation>
    </message>
    <message>
        <source>%1 does not read back as written.</source>
        <translation>%1 no se lee igual que se escribió.</translation>
    </message>
    <message>
        <source>Export map image</source>
        <translation>Exportar imagen del mapa</translation>
    </message>
    <message>
        <source>Export map values</source>
        <translation>Exportar valores del mapa</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>Imagen PNG (*.png)</translation>
    </message>
    <message>
        <source>CSV file (*.csv)</source>
        <translation>Archivo CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export map</source>
        <translation>Exportar mapa</translation>
    </message>
    <message>
        <source>Saved %1 (read back).</source>
        <translation>Se guardó %1 (releído).</translation>
    </message>
    <message>
        <source>Cancelled; the map shown is the one computed before.</source>
        <translation>Cancelado; el mapa que se muestra es el calculado antes.</translation>
    </message>
</context>
<context>
    <name>rrr::MarkerSheetDialog</name>
    <message>
        <source>Print marker sheets</source>
        <translation>Imprimir hojas de marcadores</translation>
    </message>
    <message>
        <source>The setup&apos;s markers</source>
        <translation>Los marcadores de la configuración</translation>
    </message>
    <message>
        <source>A ChArUco board (camera calibration)</source>
        <translation>Un tablero ChArUco (calibración de la cámara)</translation>
    </message>
    <message>
        <source>Print:</source>
        <translation>Imprimir:</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Elegir…</translation>
    </message>
    <message>
        <source>Setup:</source>
        <translation>Configuración:</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>How long one robot unit is on paper: a marker of size s is printed s × this</source>
        <translation>Cuánto mide en el papel una unidad del robot: un marcador de tamaño s se imprime de s × esto</translation>
    </message>
    <message>
        <source>One robot unit:</source>
        <translation>Una unidad del robot:</translation>
    </message>
    <message>
        <source>Board:</source>
        <translation>Tablero:</translation>
    </message>
    <message>
        <source>PDF (vector, A4 pages)</source>
        <translation>PDF (vectorial, páginas A4)</translation>
    </message>
    <message>
        <source>PNG (one picture a page)</source>
        <translation>PNG (una imagen por página)</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Formato:</translation>
    </message>
    <message>
        <source> dpi</source>
        <translation> ppp</translation>
    </message>
    <message>
        <source>Resolution:</source>
        <translation>Resolución:</translation>
    </message>
    <message>
        <source>markers.pdf</source>
        <translation>marcadores.pdf</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Archivo:</translation>
    </message>
    <message>
        <source>Each page has a 100 mm bar: print at 100 % (no fit to page) and measure it.</source>
        <translation>Cada página lleva una barra de 100 mm: imprima al 100 % (sin ajustar a la página) y mídala.</translation>
    </message>
    <message>
        <source>Write</source>
        <translation>Escribir</translation>
    </message>
    <message>
        <source>The robot is in %1.</source>
        <translation>El robot está en %1.</translation>
    </message>
    <message>
        <source>The robot&apos;s units are “%1”: give how many millimetres one of them is.</source>
        <translation>Las unidades del robot son «%1»: indique cuántos milímetros mide una de ellas.</translation>
    </message>
    <message>
        <source>Camera setup</source>
        <translation>Configuración de cámara</translation>
    </message>
    <message>
        <source>Camera setup (*.json);;All files (*)</source>
        <translation>Configuración de cámara (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Write the sheet</source>
        <translation>Escribir la hoja</translation>
    </message>
    <message>
        <source>PNG pictures (*.png)</source>
        <translation>Imágenes PNG (*.png)</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>No setup: choose the setup file whose markers to print.</source>
        <translation>Sin configuración: elija el archivo de configuración cuyos marcadores quiere imprimir.</translation>
    </message>
    <message>
        <source>%1 markers: base %2; platform %3.</source>
        <translation>%1 marcadores: base %2; plataforma %3.</translation>
    </message>
    <message>
        <source>A sheet is being written.</source>
        <translation>Se está escribiendo una hoja.</translation>
    </message>
    <message>
        <source>Give the file to write.</source>
        <translation>Indique el archivo que se escribirá.</translation>
    </message>
    <message>
        <source>The file must end in .pdf or .png.</source>
        <translation>El archivo debe terminar en .pdf o .png.</translation>
    </message>
    <message>
        <source>The folder %1 does not exist.</source>
        <translation>La carpeta %1 no existe.</translation>
    </message>
    <message>
        <source>Choose the setup file whose markers to print.</source>
        <translation>Elija el archivo de configuración cuyos marcadores quiere imprimir.</translation>
    </message>
    <message>
        <source>%1 markers</source>
        <translation>%1 marcadores</translation>
    </message>
    <message>
        <source>the ChArUco board %1×%2</source>
        <translation>el tablero ChArUco %1×%2</translation>
    </message>
    <message>
        <source>Not written: %1</source>
        <translation>No escrito: %1</translation>
    </message>
    <message>
        <source>Writing %1…</source>
        <translation>Escribiendo %1…</translation>
    </message>
    <message>
        <source>%1 × %2 mm</source>
        <translation>%1 × %2 mm</translation>
    </message>
    <message>
        <source>, %1 dpi</source>
        <translation>, %1 ppp</translation>
    </message>
    <message>
        <source>Wrote %1 at true scale (%2): %3. Read back: pages %4, every marker decoded (%5).</source>
        <translation>Se escribió %1 a escala real (%2): %3. Leído de nuevo: páginas %4, todos los marcadores descodificados (%5).</translation>
    </message>
</context>
<context>
    <name>rrr::NamedPoseList</name>
    <message>
        <source>A pose needs a name.</source>
        <translation>Una pose necesita un nombre.</translation>
    </message>
    <message>
        <source>There is already a pose named “%1”.</source>
        <translation>Ya existe una pose llamada «%1».</translation>
    </message>
    <message>
        <source>There is no pose %1.</source>
        <translation>No existe la pose %1.</translation>
    </message>
    <message>
        <source>The pose “%1” cannot be reached by this robot in working mode %2.</source>
        <translation>Este robot no alcanza la pose «%1» en el modo de trabajo %2.</translation>
    </message>
    <message>
        <source>The pose is not a number.</source>
        <translation>La pose no es un número.</translation>
    </message>
    <message>
        <source>Pose %1</source>
        <translation>Pose %1</translation>
    </message>
</context>
<context>
    <name>rrr::NamedPosesPanel</name>
    <message>
        <source>Store pose</source>
        <translation>Guardar pose</translation>
    </message>
    <message>
        <source>Keep the present pose and working mode under a name</source>
        <translation>Guardar con un nombre la pose y el modo de trabajo actuales</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>Ir a</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Renombrar</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Borrar</translation>
    </message>
    <message>
        <source>(%1, %2, %3°) in working mode %4</source>
        <translation>(%1, %2, %3°) en el modo de trabajo %4</translation>
    </message>
</context>
<context>
    <name>rrr::PathCsv</name>
    <message>
        <source>Cannot write “%1”: %2</source>
        <translation>No se puede escribir «%1»: %2</translation>
    </message>
    <message>
        <source>Writing “%1” failed: %2</source>
        <translation>Falló la escritura de «%1»: %2</translation>
    </message>
    <message>
        <source>“%1” reads back %2 rows, %3 were written.</source>
        <translation>Al releer «%1» hay %2 filas; se escribieron %3.</translation>
    </message>
</context>
<context>
    <name>rrr::PathModel</name>
    <message>
        <source>No placement of the drawing passes the check at any scale.</source>
        <translation>Ninguna colocación del dibujo pasa la comprobación a ninguna escala.</translation>
    </message>
    <message>
        <source>The placement is not valid (the scale must be above 0).</source>
        <translation>La colocación no es válida (la escala debe ser mayor que 0).</translation>
    </message>
    <message>
        <source>Cannot read the path file “%1”: %2</source>
        <translation>No se puede leer el archivo de trayectoria «%1»: %2</translation>
    </message>
    <message>
        <source>Waypoint %1 is not a number.</source>
        <translation>El punto de paso %1 no es un número.</translation>
    </message>
    <message>
        <source>The waypoints need at least two different points.</source>
        <translation>Los puntos de paso necesitan al menos dos puntos distintos.</translation>
    </message>
    <message>
        <source>A value of the shape is not a number.</source>
        <translation>Un valor de la figura no es un número.</translation>
    </message>
    <message>
        <source>The line starts where it ends.</source>
        <translation>La línea empieza donde termina.</translation>
    </message>
    <message>
        <source>The radius must be above 0.</source>
        <translation>El radio debe ser mayor que 0.</translation>
    </message>
    <message>
        <source>The arc&apos;s sweep must not be 0.</source>
        <translation>El barrido del arco no debe ser 0.</translation>
    </message>
    <message>
        <source>The rectangle&apos;s width and height must be above 0.</source>
        <translation>El ancho y el alto del rectángulo deben ser mayores que 0.</translation>
    </message>
    <message>
        <source>A polygon needs at least 3 sides.</source>
        <translation>Un polígono necesita al menos 3 lados.</translation>
    </message>
    <message>
        <source>The shape is not valid: %1</source>
        <translation>La figura no es válida: %1</translation>
    </message>
    <message>
        <source>segment %1 (line %2)</source>
        <translation>el segmento %1 (línea %2)</translation>
    </message>
    <message>
        <source>segment %1</source>
        <translation>el segmento %1</translation>
    </message>
    <message>
        <source>Constant feed: %1 has no feed; give a feed.</source>
        <translation>Avance constante: %1 no tiene avance; indique un avance.</translation>
    </message>
    <message>
        <source>The path is too long to be timed.</source>
        <translation>La trayectoria es demasiado larga para temporizarla.</translation>
    </message>
    <message>
        <source>The path cannot be timed at %1.</source>
        <translation>La trayectoria no se puede temporizar en %1.</translation>
    </message>
    <message>
        <source>The timing limits are not valid (each must be above 0).</source>
        <translation>Los límites de la temporización no son válidos (cada uno debe ser mayor que 0).</translation>
    </message>
    <message>
        <source>The trajectory (%1 s) is too long to be sampled.</source>
        <translation>La trayectoria (%1 s) es demasiado larga para muestrearla.</translation>
    </message>
    <message>
        <source>chain %1 cannot reach its platform joint (off by %2 %3)</source>
        <translation>la cadena %1 no alcanza su articulación de la plataforma (le faltan %2 %3)</translation>
    </message>
    <message>
        <source>near a type I singularity: chain %1 closeness %2 &lt; %3</source>
        <translation>cerca de una singularidad de tipo I: cercanía de la cadena %1 %2 &lt; %3</translation>
    </message>
    <message>
        <source>near a type II singularity: closeness %1 &lt; %2</source>
        <translation>cerca de una singularidad de tipo II: cercanía %1 &lt; %2</translation>
    </message>
    <message>
        <source>crank %1 at %2° is outside its limit %3°</source>
        <translation>la manivela %1 en %2° está fuera de su límite %3°</translation>
    </message>
    <message>
        <source>crank %1 turns at %2°/s, over its limit %3°/s</source>
        <translation>la manivela %1 gira a %2°/s, por encima de su límite %3°/s</translation>
    </message>
    <message>
        <source>crank %1 accelerates at %2°/s², over its limit %3°/s²</source>
        <translation>la manivela %1 acelera a %2°/s², por encima de su límite %3°/s²</translation>
    </message>
    <message>
        <source>at %1 %2 along the path (segment %3</source>
        <translation>a %1 %2 a lo largo de la trayectoria (segmento %3</translation>
    </message>
    <message>
        <source>, line %1</source>
        <translation>, línea %1</translation>
    </message>
    <message>
        <source>, t = %1 s</source>
        <translation>, t = %1 s</translation>
    </message>
    <message>
        <source>Fails %1: %2.</source>
        <translation>Falla %1: %2.</translation>
    </message>
    <message>
        <source>There is no drawing to fit: import a file first.</source>
        <translation>No hay dibujo que ajustar: importe antes un archivo.</translation>
    </message>
    <message>
        <source>The margin must be 0 or more.</source>
        <translation>El margen debe ser 0 o más.</translation>
    </message>
</context>
<context>
    <name>rrr::PathPanel</name>
    <message>
        <source>Fit to the workspace</source>
        <translation>Ajustar al espacio de trabajo</translation>
    </message>
    <message>
        <source>Fitted: scale %1, origin at %2, %3, rotation %4°</source>
        <translation>Ajustado: escala %1, origen en %2, %3, giro %4°</translation>
    </message>
    <message>
        <source>Ignored: %1</source>
        <translation>Ignorado: %1</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Trayectoria</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>Figura</translation>
    </message>
    <message>
        <source>Waypoints</source>
        <translation>Puntos de paso</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Archivo</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>Línea</translation>
    </message>
    <message>
        <source>Arc</source>
        <translation>Arco</translation>
    </message>
    <message>
        <source>Circle</source>
        <translation>Circunferencia</translation>
    </message>
    <message>
        <source>Rectangle</source>
        <translation>Rectángulo</translation>
    </message>
    <message>
        <source>Regular polygon</source>
        <translation>Polígono regular</translation>
    </message>
    <message>
        <source>Counter-clockwise</source>
        <translation>Antihorario</translation>
    </message>
    <message>
        <source>φ changes along the shape</source>
        <translation>φ cambia a lo largo de la figura</translation>
    </message>
    <message>
        <source>Centre X</source>
        <translation>Centro X</translation>
    </message>
    <message>
        <source>Centre Y</source>
        <translation>Centro Y</translation>
    </message>
    <message>
        <source>From X</source>
        <translation>Desde X</translation>
    </message>
    <message>
        <source>From Y</source>
        <translation>Desde Y</translation>
    </message>
    <message>
        <source>To X</source>
        <translation>Hasta X</translation>
    </message>
    <message>
        <source>To Y</source>
        <translation>Hasta Y</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Radio</translation>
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
        <source>Sides</source>
        <translation>Lados</translation>
    </message>
    <message>
        <source>Start angle</source>
        <translation>Ángulo inicial</translation>
    </message>
    <message>
        <source>Sweep</source>
        <translation>Barrido</translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation>Giro</translation>
    </message>
    <message>
        <source>φ at the start</source>
        <translation>φ al inicio</translation>
    </message>
    <message>
        <source>φ at the end</source>
        <translation>φ al final</translation>
    </message>
    <message>
        <source>Direction of the first point from the centre, from +x, counter-clockwise</source>
        <translation>Dirección del primer punto desde el centro, desde +x, en sentido antihorario</translation>
    </message>
    <message>
        <source>Angle the arc turns through: positive counter-clockwise, negative clockwise</source>
        <translation>Ángulo que recorre el arco: positivo antihorario, negativo horario</translation>
    </message>
    <message>
        <source>Create</source>
        <translation>Crear</translation>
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
        <source>φ (°)</source>
        <translation>φ (°)</translation>
    </message>
    <message>
        <source>Add row</source>
        <translation>Añadir fila</translation>
    </message>
    <message>
        <source>Remove row</source>
        <translation>Quitar fila</translation>
    </message>
    <message>
        <source>Use waypoints</source>
        <translation>Usar los puntos</translation>
    </message>
    <message>
        <source>Import file…</source>
        <translation>Importar archivo…</translation>
    </message>
    <message>
        <source>G-code (.gcode, .nc, .ngc), waypoints (.csv), path JSON (.json) or an SVG drawing (.svg)</source>
        <translation>G-code (.gcode, .nc, .ngc), puntos de paso (.csv), JSON de trayectoria (.json) o un dibujo SVG (.svg)</translation>
    </message>
    <message>
        <source>Mode and timing</source>
        <translation>Modo y temporización</translation>
    </message>
    <message>
        <source>Robot&apos;s present mode</source>
        <translation>Modo actual del robot</translation>
    </message>
    <message>
        <source>The working mode the whole path is followed in</source>
        <translation>El modo de trabajo en que se recorre toda la trayectoria</translation>
    </message>
    <message>
        <source>Working mode</source>
        <translation>Modo de trabajo</translation>
    </message>
    <message>
        <source>Time-optimal</source>
        <translation>Tiempo óptimo</translation>
    </message>
    <message>
        <source>Constant feed</source>
        <translation>Avance constante</translation>
    </message>
    <message>
        <source>Time-optimal: as fast as the crank limits allow (and the feed, if given). Constant feed: every segment at its feed.</source>
        <translation>Tiempo óptimo: tan rápido como lo permiten los límites de las manivelas (y el avance, si se da). Avance constante: cada segmento a su avance.</translation>
    </message>
    <message>
        <source>Timing</source>
        <translation>Temporización</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>Path speed in robot units per minute (0: none); G-code F words also count</source>
        <translation>Velocidad sobre la trayectoria en unidades del robot por minuto (0: ninguna); las palabras F del G-code también cuentan</translation>
    </message>
    <message>
        <source>Feed</source>
        <translation>Avance</translation>
    </message>
    <message>
        <source>Crank speed limit of every motor</source>
        <translation>Límite de velocidad de manivela de cada motor</translation>
    </message>
    <message>
        <source>Crank acceleration limit of every motor</source>
        <translation>Límite de aceleración de manivela de cada motor</translation>
    </message>
    <message>
        <source>Crank speed</source>
        <translation>Velocidad de manivela</translation>
    </message>
    <message>
        <source>Crank acceleration</source>
        <translation>Aceleración de manivela</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trayectoria temporizada</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Longitud</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duración</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Exportar CSV…</translation>
    </message>
    <message>
        <source>One row per sample: t, s, x, y, φ, θ1…θ6, their rates and accelerations, both closenesses</source>
        <translation>Una fila por muestra: t, s, x, y, φ, θ1…θ6, sus velocidades y aceleraciones, ambas cercanías</translation>
    </message>
    <message>
        <source>X (%1)</source>
        <translation>X (%1)</translation>
    </message>
    <message>
        <source>Y (%1)</source>
        <translation>Y (%1)</translation>
    </message>
    <message>
        <source>Waypoint row %1, column %2: not a number.</source>
        <translation>Punto de paso, fila %1, columna %2: no es un número.</translation>
    </message>
    <message>
        <source>Import path</source>
        <translation>Importar trayectoria</translation>
    </message>
    <message>
        <source>Path files (*.gcode *.nc *.ngc *.csv *.json *.svg);;All files (*)</source>
        <translation>Archivos de trayectoria (*.gcode *.nc *.ngc *.csv *.json *.svg);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>There is no trajectory to export.</source>
        <translation>No hay trayectoria que exportar.</translation>
    </message>
    <message>
        <source>Export samples</source>
        <translation>Exportar muestras</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>No file was chosen.</source>
        <translation>No se eligió ningún archivo.</translation>
    </message>
    <message>
        <source>Robot&apos;s present mode (%1)</source>
        <translation>Modo actual del robot (%1)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 at %2 Hz</source>
        <translation>%1 a %2 Hz</translation>
    </message>
    <message>
        <source>No path yet: create a shape, enter waypoints or import a file.</source>
        <translation>Aún no hay trayectoria: cree una figura, introduzca puntos de paso o importe un archivo.</translation>
    </message>
    <message>
        <source>The robot can follow this path in working mode %1.</source>
        <translation>El robot puede seguir esta trayectoria en el modo de trabajo %1.</translation>
    </message>
    <message>
        <source>Export video…</source>
        <translation>Exportar video…</translation>
    </message>
    <message>
        <source>The animation as MP4 (or AVI), at a chosen size and frame rate</source>
        <translation>La animación en MP4 (o AVI), con el tamaño y los cuadros por segundo elegidos</translation>
    </message>
    <message>
        <source>A video is being written already.</source>
        <translation>Ya se está escribiendo un video.</translation>
    </message>
    <message>
        <source>From the file&apos;s words (M3/M5, M300 servo, laser S, Z)</source>
        <translation>Según las palabras del archivo (M3/M5, servo M300, láser S, Z)</translation>
    </message>
    <message>
        <source>Z (Z ≤ 0 down)</source>
        <translation>Z (Z ≤ 0 abajo)</translation>
    </message>
    <message>
        <source>How the G-code file moves the pen: chosen from the file&apos;s own words, or always a Z word (Z ≤ 0 down, Z &gt; 0 up); the file is read again when this changes</source>
        <translation>Cómo mueve la pluma el archivo G-code: según las palabras del propio archivo, o siempre una palabra Z (Z ≤ 0 abajo, Z &gt; 0 arriba); al cambiarlo, el archivo se vuelve a leer</translation>
    </message>
    <message>
        <source>Pen</source>
        <translation>Pluma</translation>
    </message>
    <message>
        <source>Where the file&apos;s origin goes on the robot&apos;s plane</source>
        <translation>Adónde va el origen del archivo en el plano del robot</translation>
    </message>
    <message>
        <source>The drawing&apos;s rotation about its origin, counter-clockwise</source>
        <translation>El giro del dibujo alrededor de su origen, en sentido antihorario</translation>
    </message>
    <message>
        <source>The drawing&apos;s scale about its origin (above 0; it never mirrors)</source>
        <translation>La escala del dibujo alrededor de su origen (mayor que 0; nunca lo refleja)</translation>
    </message>
    <message>
        <source>Origin X</source>
        <translation>Origen X</translation>
    </message>
    <message>
        <source>Origin Y</source>
        <translation>Origen Y</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Escala</translation>
    </message>
    <message>
        <source>Places the drawing at the largest scale, and the position and rotation, at which the whole drawing passes the check</source>
        <translation>Coloca el dibujo a la mayor escala, y en la posición y el giro, a los que todo el dibujo pasa la comprobación</translation>
    </message>
    <message>
        <source>%1 is out of range for this field (%2 to %3).</source>
        <translation>%1 está fuera del intervalo de este campo (de %2 a %3).</translation>
    </message>
</context>
<context>
    <name>rrr::PathPlots</name>
    <message>
        <source>Angles</source>
        <translation>Ángulos</translation>
    </message>
    <message>
        <source>Rates</source>
        <translation>Velocidades</translation>
    </message>
    <message>
        <source>Accelerations</source>
        <translation>Aceleraciones</translation>
    </message>
    <message>
        <source>Closeness</source>
        <translation>Cercanía</translation>
    </message>
    <message>
        <source>No trajectory: create a path or import one in the Path dock.</source>
        <translation>Sin trayectoria: cree una o impórtela en el panel Trayectoria.</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>+speed limit</source>
        <translation>+límite de velocidad</translation>
    </message>
    <message>
        <source>−speed limit</source>
        <translation>−límite de velocidad</translation>
    </message>
    <message>
        <source>+acceleration limit</source>
        <translation>+límite de aceleración</translation>
    </message>
    <message>
        <source>−acceleration limit</source>
        <translation>−límite de aceleración</translation>
    </message>
    <message>
        <source>closeness</source>
        <translation>cercanía</translation>
    </message>
    <message>
        <source>type I</source>
        <translation>tipo I</translation>
    </message>
    <message>
        <source>type II</source>
        <translation>tipo II</translation>
    </message>
    <message>
        <source>threshold %1</source>
        <translation>umbral %1</translation>
    </message>
    <message>
        <source>(°)</source>
        <translation>(°)</translation>
    </message>
    <message>
        <source>(°/s)</source>
        <translation>(°/s)</translation>
    </message>
    <message>
        <source>(°/s²)</source>
        <translation>(°/s²)</translation>
    </message>
</context>
<context>
    <name>rrr::PathRunPanel</name>
    <message>
        <source>Run on machine</source>
        <translation>Ejecutar en la máquina</translation>
    </message>
    <message>
        <source>Moves the machine to the path&apos;s start along a checked crank path, then runs the timed path (the Machine dock&apos;s connection, limits and E-stop)</source>
        <translation>Lleva la máquina al inicio de la trayectoria por un recorrido de manivelas verificado y luego ejecuta la trayectoria temporizada (con la conexión, los límites y el paro de emergencia del panel Máquina)</translation>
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
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Decelerates and drops the rest of the run</source>
        <translation>Frena y descarta el resto de la ejecución</translation>
    </message>
    <message>
        <source>A run is in progress.</source>
        <translation>Hay una ejecución en curso.</translation>
    </message>
    <message>
        <source>There is no path to run.</source>
        <translation>No hay trayectoria que ejecutar.</translation>
    </message>
    <message>
        <source>The path has no trajectory: %1</source>
        <translation>La trayectoria no está temporizada: %1</translation>
    </message>
    <message>
        <source>The path fails its check, so it is not run: %1</source>
        <translation>La trayectoria no pasa su verificación, así que no se ejecuta: %1</translation>
    </message>
    <message>
        <source>The path has no trajectory.</source>
        <translation>La trayectoria no está temporizada.</translation>
    </message>
    <message>
        <source>Run refused: %1</source>
        <translation>Ejecución rechazada: %1</translation>
    </message>
    <message>
        <source>Moving to the path&apos;s start…</source>
        <translation>Yendo al inicio de la trayectoria…</translation>
    </message>
    <message>
        <source>Segment %1 of %2 · %3 s of %4 s</source>
        <translation>Segmento %1 de %2 · %3 s de %4 s</translation>
    </message>
    <message>
        <source> · path segment %1</source>
        <translation> · segmento %1 de la trayectoria</translation>
    </message>
    <message>
        <source>, line %1</source>
        <translation>, línea %1</translation>
    </message>
    <message>
        <source>Run done: the machine is idle at the path&apos;s last point (%1 s, %2 segments).</source>
        <translation>Ejecución terminada: la máquina está en reposo en el último punto de la trayectoria (%1 s, %2 segmentos).</translation>
    </message>
    <message>
        <source>Run cancelled</source>
        <translation>Ejecución cancelada</translation>
    </message>
    <message>
        <source>Run stopped</source>
        <translation>Ejecución detenida</translation>
    </message>
    <message>
        <source>Run aborted</source>
        <translation>Ejecución abortada</translation>
    </message>
    <message>
        <source>Run lost</source>
        <translation>Ejecución perdida</translation>
    </message>
    <message>
        <source>no reason given</source>
        <translation>sin motivo indicado</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Held: Resume goes on, Cancel drops the rest.</source>
        <translation>En pausa: Reanudar continúa, Cancelar descarta el resto.</translation>
    </message>
    <message>
        <source>Ready: %1 s on %2.</source>
        <translation>Lista: %1 s en %2.</translation>
    </message>
    <message>
        <source>Resume refused: %1</source>
        <translation>Reanudación rechazada: %1</translation>
    </message>
    <message>
        <source>Paused at the program pause (M0/M1) on line %1: the machine is idle there with the pen up. Resume goes on; Cancel or the E-stop end the run.</source>
        <translation>En pausa en la pausa del programa (M0/M1) de la línea %1: la máquina queda en reposo ahí con la pluma arriba. Reanudar sigue; Cancelar o el paro de emergencia terminan la ejecución.</translation>
    </message>
    <message>
        <source>Paused at line %1: Resume goes on, Cancel ends the run.</source>
        <translation>En pausa en la línea %1: Reanudar sigue, Cancelar termina la ejecución.</translation>
    </message>
    <message>
        <source>Ready: %1 s on %2; the run pauses at each M0/M1 (%3 in the path).</source>
        <translation>Lista: %1 s en %2; la ejecución se pausa en cada M0/M1 (%3 en la trayectoria).</translation>
    </message>
</context>
<context>
    <name>rrr::PathTimeline</name>
    <message>
        <source>Play</source>
        <translation>Reproducir</translation>
    </message>
    <message>
        <source>Back to the start</source>
        <translation>Volver al inicio</translation>
    </message>
    <message>
        <source>One frame back</source>
        <translation>Un cuadro atrás</translation>
    </message>
    <message>
        <source>One frame forward</source>
        <translation>Un cuadro adelante</translation>
    </message>
    <message>
        <source>Drag to scrub along the path</source>
        <translation>Arrastre para recorrer la trayectoria</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>Velocidad de reproducción</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>Repetir</translation>
    </message>
    <message>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
</context>
<context>
    <name>rrr::PausedRun</name>
    <message>
        <source>a run is in progress</source>
        <translation>hay una ejecución en curso</translation>
    </message>
    <message>
        <source>the path has no trajectory</source>
        <translation>la trayectoria no tiene temporización</translation>
    </message>
    <message>
        <source>the run is not paused</source>
        <translation>la ejecución no está en pausa</translation>
    </message>
    <message>
        <source>cancelled at the pause</source>
        <translation>cancelada en la pausa</translation>
    </message>
    <message>
        <source>E-stop at the pause</source>
        <translation>paro de emergencia en la pausa</translation>
    </message>
</context>
<context>
    <name>rrr::RobotCalibrationDialog</name>
    <message>
        <source>Calibrate robot</source>
        <translation>Calibrar robot</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Take sample</source>
        <translation>Tomar muestra</translation>
    </message>
    <message>
        <source>The machine&apos;s present commanded cranks and a fresh camera measurement</source>
        <translation>Las manivelas ordenadas en este momento a la máquina y una medida reciente de la cámara</translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation>Quitar las seleccionadas</translation>
    </message>
    <message>
        <source>Load samples…</source>
        <translation>Cargar muestras…</translation>
    </message>
    <message>
        <source>Save samples…</source>
        <translation>Guardar muestras…</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>Collect automatically</source>
        <translation>Recoger automáticamente</translation>
    </message>
    <message>
        <source>Visit poses spread over the workspace for identification, measuring each</source>
        <translation>Visitar poses repartidas por el espacio de trabajo para la identificación, midiendo cada una</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>%v of %m poses</source>
        <translation>%v de %m poses</translation>
    </message>
    <message>
        <source>Poses:</source>
        <translation>Poses:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Velocidad:</translation>
    </message>
    <message>
        <source>Identification</source>
        <translation>Identificación</translation>
    </message>
    <message>
        <source>Identify</source>
        <translation>Identificar</translation>
    </message>
    <message>
        <source>Save calibrated robot as…</source>
        <translation>Guardar el robot calibrado como…</translation>
    </message>
    <message>
        <source>Use in the studio</source>
        <translation>Usar en el estudio</translation>
    </message>
    <message>
        <source>Load the calibrated robot into the document (Edit → Undo takes it back)</source>
        <translation>Cargar el robot calibrado en el documento (Editar → Deshacer lo revierte)</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parámetro</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Nominal</source>
        <translation>Nominal</translation>
    </message>
    <message>
        <source>Identified</source>
        <translation>Identificado</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Cambio</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Cerrar</translation>
    </message>
    <message>
        <source>Load samples</source>
        <translation>Cargar muestras</translation>
    </message>
    <message>
        <source>Samples (*.csv);;All files (*)</source>
        <translation>Muestras (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Save samples</source>
        <translation>Guardar muestras</translation>
    </message>
    <message>
        <source>Samples (*.csv)</source>
        <translation>Muestras (*.csv)</translation>
    </message>
    <message>
        <source>Save calibrated robot as</source>
        <translation>Guardar el robot calibrado como</translation>
    </message>
    <message>
        <source>Robot files (*.json)</source>
        <translation>Archivos de robot (*.json)</translation>
    </message>
    <message>
        <source>Sample %1 taken.</source>
        <translation>Muestra %1 tomada.</translation>
    </message>
    <message>
        <source>Visiting the planned poses: %1…</source>
        <translation>Visitando las poses planeadas: %1…</translation>
    </message>
    <message>
        <source>Identified from %1 samples.</source>
        <translation>Identificado a partir de %1 muestras.</translation>
    </message>
    <message>
        <source>The identification failed: %1</source>
        <translation>La identificación falló: %1</translation>
    </message>
    <message>
        <source>No sample taken: %1</source>
        <translation>No se tomó la muestra: %1</translation>
    </message>
    <message>
        <source>Measuring…</source>
        <translation>Midiendo…</translation>
    </message>
    <message>
        <source>Cannot collect: %1</source>
        <translation>No se puede recoger: %1</translation>
    </message>
    <message>
        <source>Planning the poses…</source>
        <translation>Planeando las poses…</translation>
    </message>
    <message>
        <source>Planning the poses… (no camera pose yet: the camera&apos;s view is not checked)</source>
        <translation>Planeando las poses… (aún no hay pose de la cámara: no se comprueba lo que ve la cámara)</translation>
    </message>
    <message>
        <source>Cannot identify: %1</source>
        <translation>No se puede identificar: %1</translation>
    </message>
    <message>
        <source>Identifying…</source>
        <translation>Identificando…</translation>
    </message>
    <message>
        <source>Loaded %1 samples from %2.</source>
        <translation>Se cargaron %1 muestras de %2.</translation>
    </message>
    <message>
        <source>%1 samples of %2</source>
        <translation>%1 muestras de %2</translation>
    </message>
    <message>
        <source>Saved %1 samples to %2 (read back).</source>
        <translation>Se guardaron %1 muestras en %2 (leídas de nuevo).</translation>
    </message>
    <message>
        <source>Saved the calibrated robot to %1 (read back).</source>
        <translation>Se guardó el robot calibrado en %1 (leído de nuevo).</translation>
    </message>
    <message>
        <source>identify the robot first</source>
        <translation>identifique primero el robot</translation>
    </message>
    <message>
        <source>Cannot use it: %1</source>
        <translation>No se puede usar: %1</translation>
    </message>
    <message>
        <source>the model refused the robot</source>
        <translation>el modelo rechazó el robot</translation>
    </message>
    <message>
        <source>The studio now uses the calibrated robot (Edit → Undo takes it back).</source>
        <translation>El estudio usa ahora el robot calibrado (Editar → Deshacer lo revierte).</translation>
    </message>
    <message>
        <source>The studio now uses the calibrated robot, at its home pose: it does not reach the pose it was at (Edit → Undo takes it back).</source>
        <translation>El estudio usa ahora el robot calibrado, en su pose de inicio: no alcanza la pose en la que estaba (Editar → Deshacer lo revierte).</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>θ1 (°)</source>
        <translation>θ1 (°)</translation>
    </message>
    <message>
        <source>θ3 (°)</source>
        <translation>θ3 (°)</translation>
    </message>
    <message>
        <source>θ5 (°)</source>
        <translation>θ5 (°)</translation>
    </message>
    <message>
        <source>x (%1)</source>
        <translation>x (%1)</translation>
    </message>
    <message>
        <source>y (%1)</source>
        <translation>y (%1)</translation>
    </message>
    <message>
        <source>φ (°)</source>
        <translation>φ (°)</translation>
    </message>
    <message>
        <source>σx (%1)</source>
        <translation>σx (%1)</translation>
    </message>
    <message>
        <source>σy (%1)</source>
        <translation>σy (%1)</translation>
    </message>
    <message>
        <source>σφ (°)</source>
        <translation>σφ (°)</translation>
    </message>
    <message>
        <source>%1 (by hand)</source>
        <translation>%1 (a mano)</translation>
    </message>
    <message>
        <source>%1 (pose %2)</source>
        <translation>%1 (pose %2)</translation>
    </message>
    <message>
        <source>%1 (file)</source>
        <translation>%1 (archivo)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Not identified yet: take or load at least %1 samples (30 or more spread over the workspace are better), then Identify.</source>
        <translation>Aún sin identificar: tome o cargue al menos %1 muestras (mejor 30 o más repartidas por el espacio de trabajo) y pulse Identificar.</translation>
    </message>
    <message>
        <source>identified</source>
        <translation>identificado</translation>
    </message>
    <message>
        <source>fixed (not identifiable)</source>
        <translation>fijo (no identificable)</translation>
    </message>
    <message>
        <source>%1 of %2 parameters identified; the identification Jacobian has rank %1 and condition %3%4.</source>
        <translation>%1 de %2 parámetros identificados; el jacobiano de la identificación tiene rango %1 y condición %3%4.</translation>
    </message>
    <message>
        <source> (weighted by the samples&apos; pose covariance)</source>
        <translation> (ponderado por la covarianza de la pose de las muestras)</translation>
    </message>
    <message>
        <source>Pose error before: RMS %1 %2, %3°; max %4 %2, %5°.</source>
        <translation>Error de pose antes: RMS %1 %2, %3°; máx. %4 %2, %5°.</translation>
    </message>
    <message>
        <source>Pose error after: RMS %1 %2, %3°; max %4 %2, %5°.</source>
        <translation>Error de pose después: RMS %1 %2, %3°; máx. %4 %2, %5°.</translation>
    </message>
    <message>
        <source>Samples without an assembly mode: %1 before, %2 after.</source>
        <translation>Muestras sin modo de ensamble: %1 antes, %2 después.</translation>
    </message>
    <message>
        <source>Closure residual RMS: %1 → %2 %3.</source>
        <translation>RMS del residuo de cierre: %1 → %2 %3.</translation>
    </message>
    <message>
        <source>Crank zero offsets (real = commanded + offset): %1°, %2°, %3° — a robot file has no place for them: apply them with Set zero.</source>
        <translation>Desfases del cero de las manivelas (real = ordenado + desfase): %1°, %2°, %3°; un archivo de robot no tiene sitio para ellos: aplíquelos con Fijar cero.</translation>
    </message>
    <message>
        <source>Computed in %1 ms.</source>
        <translation>Calculado en %1 ms.</translation>
    </message>
    <message>
        <source>Not now: %1</source>
        <translation>Ahora no: %1</translation>
    </message>
    <message>
        <source>no machine</source>
        <translation>sin máquina</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>sin conectar</translation>
    </message>
    <message>
        <source>, not zeroed</source>
        <translation>, sin cero</translation>
    </message>
    <message>
        <source>no camera</source>
        <translation>sin cámara</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en marcha</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>arrancando</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>en pausa</translation>
    </message>
    <message>
        <source>not running (start it in the Camera dock)</source>
        <translation>detenida (póngala en marcha en el panel Cámara)</translation>
    </message>
    <message>
        <source>ready</source>
        <translation>lista</translation>
    </message>
    <message>
        <source>Robot: %1 (nominal geometry). Machine: %2. Camera: %3. Collection working mode: %4.</source>
        <translation>Robot: %1 (geometría nominal). Máquina: %2. Cámara: %3. Modo de trabajo de la recogida: %4.</translation>
    </message>
</context>
<context>
    <name>rrr::RobotCalibrator</name>
    <message>
        <source>wait until the present task ends</source>
        <translation>espere a que termine la tarea en curso</translation>
    </message>
    <message>
        <source>there is no machine</source>
        <translation>no hay máquina</translation>
    </message>
    <message>
        <source>there is no camera</source>
        <translation>no hay cámara</translation>
    </message>
    <message>
        <source>the machine does not stand at its commanded position</source>
        <translation>la máquina no está en su posición ordenada</translation>
    </message>
    <message>
        <source>No sample taken: %1</source>
        <translation>No se tomó la muestra: %1</translation>
    </message>
    <message>
        <source>No sample taken: the machine moved while the camera measured</source>
        <translation>No se tomó la muestra: la máquina se movió mientras la cámara medía</translation>
    </message>
    <message>
        <source>the number of poses must be from %1 to 1000</source>
        <translation>el número de poses debe ser de %1 a 1000</translation>
    </message>
    <message>
        <source>the crank speed must be from 0.1 to 10000 °/s</source>
        <translation>la velocidad de las manivelas debe ser de 0,1 a 10000 °/s</translation>
    </message>
    <message>
        <source>Cancelled before the first move; no samples taken.</source>
        <translation>Cancelado antes del primer movimiento; no se tomaron muestras.</translation>
    </message>
    <message>
        <source>No poses to visit: %1</source>
        <translation>No hay poses que visitar: %1</translation>
    </message>
    <message>
        <source>The collection was refused: %1</source>
        <translation>La recogida fue rechazada: %1</translation>
    </message>
    <message>
        <source>Collected %1 samples.</source>
        <translation>Se recogieron %1 muestras.</translation>
    </message>
    <message>
        <source>Cancelled at pose %1; samples kept: %2.</source>
        <translation>Cancelado en la pose %1; muestras conservadas: %2.</translation>
    </message>
    <message>
        <source>Stopped at pose %1: %2; samples kept: %3.</source>
        <translation>Detenido en la pose %1: %2; muestras conservadas: %3.</translation>
    </message>
    <message>
        <source>the identification needs at least %1 samples; there are %2</source>
        <translation>la identificación necesita al menos %1 muestras; hay %2</translation>
    </message>
    <message>
        <source>Cannot read the samples:
%1</source>
        <translation>No se pueden leer las muestras:
%1</translation>
    </message>
    <message>
        <source>Cannot save the samples:
%1</source>
        <translation>No se pueden guardar las muestras:
%1</translation>
    </message>
    <message>
        <source>Identify the robot first.</source>
        <translation>Identifique primero el robot.</translation>
    </message>
    <message>
        <source>Cannot save the calibrated robot:
%1</source>
        <translation>No se puede guardar el robot calibrado:
%1</translation>
    </message>
</context>
<context>
    <name>rrr::RobotError</name>
    <message>
        <source>missing</source>
        <translation>falta</translation>
    </message>
    <message>
        <source>must be a number, got %1</source>
        <translation>debe ser un número, pero es %1</translation>
    </message>
    <message>
        <source>must be finite</source>
        <translation>debe ser finito</translation>
    </message>
    <message>
        <source>must be an array of %1</source>
        <translation>debe ser una lista de %1</translation>
    </message>
    <message>
        <source>must have %1 entries, has %2</source>
        <translation>debe tener %1 elementos, tiene %2</translation>
    </message>
    <message>
        <source>must be a string</source>
        <translation>debe ser un texto</translation>
    </message>
    <message>
        <source>given twice</source>
        <translation>aparece dos veces</translation>
    </message>
    <message>
        <source>not valid JSON (%1)</source>
        <translation>no es JSON válido (%1)</translation>
    </message>
    <message>
        <source>must hold a JSON object</source>
        <translation>debe contener un objeto JSON</translation>
    </message>
    <message>
        <source>unknown key</source>
        <translation>clave desconocida</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is a directory, not a robot file</source>
        <translation>«%1» es una carpeta, no un archivo de robot</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;</source>
        <translation>no se puede abrir «%1»</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos;</source>
        <translation>no se puede leer «%1»</translation>
    </message>
    <message>
        <source>unknown preset &apos;%1&apos; (presets: %2; or give a .json file path)</source>
        <translation>robot predefinido desconocido «%1» (predefinidos: %2; o indique la ruta de un archivo .json)</translation>
    </message>
    <message>
        <source>must be finite numbers</source>
        <translation>deben ser números finitos</translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation>debe ser un número finito</translation>
    </message>
    <message>
        <source>must be positive</source>
        <translation>debe ser positivo</translation>
    </message>
    <message>
        <source>too small for a robot of this size</source>
        <translation>demasiado pequeño para un robot de este tamaño</translation>
    </message>
    <message>
        <source>coincides with %1</source>
        <translation>coincide con %1</translation>
    </message>
    <message>
        <source>joints are collinear or coincide (degenerate platform)</source>
        <translation>las articulaciones están alineadas o coinciden (plataforma degenerada)</translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <translation>%1 (en %2)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a regular file</source>
        <translation>«%1» no es un archivo normal</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is larger than 1 MiB, too large for a robot file</source>
        <translation>«%1» ocupa más de 1 MiB, demasiado para un archivo de robot</translation>
    </message>
    <message>
        <source>coordinates must be at most 1e100 in magnitude (rescale the units)</source>
        <translation>las coordenadas deben ser a lo sumo 1e100 en magnitud (cambie la escala de las unidades)</translation>
    </message>
    <message>
        <source>must be between 1e-100 and 1e100 (rescale the units)</source>
        <translation>debe estar entre 1e-100 y 1e100 (cambie la escala de las unidades)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; does not read back as written</source>
        <translation>«%1» no se lee igual que se escribió</translation>
    </message>
    <message>
        <source>must be an object of named [x, y] points</source>
        <translation>debe ser un objeto de puntos [x, y] con nombre</translation>
    </message>
    <message>
        <source>nested deeper than %1 levels</source>
        <translation>anidado a más de %1 niveles</translation>
    </message>
    <message>
        <source>must be a JSON object</source>
        <translation>debe ser un objeto JSON</translation>
    </message>
    <message>
        <source>must be true or false, got %1</source>
        <translation>debe ser true o false, pero es %1</translation>
    </message>
    <message>
        <source>must be an integer, got %1</source>
        <translation>debe ser un número entero, pero es %1</translation>
    </message>
    <message>
        <source>must be between %1 and %2</source>
        <translation>debe estar entre %1 y %2</translation>
    </message>
    <message>
        <source>must be a working mode such as &quot;+-+&quot;</source>
        <translation>debe ser un modo de trabajo como &quot;+-+&quot;</translation>
    </message>
    <message>
        <source>must be line, arc, circle, rectangle or polygon, not &apos;%1&apos;</source>
        <translation>debe ser line, arc, circle, rectangle o polygon, no «%1»</translation>
    </message>
    <message>
        <source>must be a whole number from 3 to 1000</source>
        <translation>debe ser un número entero de 3 a 1000</translation>
    </message>
    <message>
        <source>must be an array of [x, y, phi]</source>
        <translation>debe ser una lista de [x, y, phi]</translation>
    </message>
    <message>
        <source>has more than %1 entries</source>
        <translation>tiene más de %1 elementos</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>no debe estar vacío</translation>
    </message>
    <message>
        <source>must be none, shape, waypoints or file, not &apos;%1&apos;</source>
        <translation>debe ser none, shape, waypoints o file, no «%1»</translation>
    </message>
    <message>
        <source>not used by the source &apos;%1&apos;</source>
        <translation>no se usa con el origen «%1»</translation>
    </message>
    <message>
        <source>must be optimal or feed, not &apos;%1&apos;</source>
        <translation>debe ser optimal o feed, no «%1»</translation>
    </message>
    <message>
        <source>is longer than %1 bytes</source>
        <translation>tiene más de %1 bytes</translation>
    </message>
    <message>
        <source>is larger than %1 bytes</source>
        <translation>ocupa más de %1 bytes</translation>
    </message>
    <message>
        <source>must be &quot;%1&quot;: this is not a session file</source>
        <translation>debe ser &quot;%1&quot;: no es un archivo de sesión</translation>
    </message>
    <message>
        <source>must be a whole number from 1</source>
        <translation>debe ser un número entero desde 1</translation>
    </message>
    <message>
        <source>%1 is newer than this program reads (%2)</source>
        <translation>%1 es más nuevo de lo que lee este programa (%2)</translation>
    </message>
    <message>
        <source>must be an array</source>
        <translation>debe ser una lista</translation>
    </message>
    <message>
        <source>&apos;%1&apos; was written but does not read back: %2</source>
        <translation>«%1» se escribió pero no se puede releer: %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is a directory, not %2</source>
        <translation>«%1» es una carpeta, no %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is too large for %2</source>
        <translation>«%1» es demasiado grande para %2</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;</source>
        <translation>no se puede escribir «%1»</translation>
    </message>
    <message>
        <source>a tool point needs a name</source>
        <translation>un punto de herramienta necesita un nombre</translation>
    </message>
    <message>
        <source>&quot;P&quot; is the platform&apos;s own point, not a tool name</source>
        <translation>&quot;P&quot; es el punto propio de la plataforma, no un nombre de herramienta</translation>
    </message>
    <message>
        <source>must be m (M3/M5) or z (Z too), not &apos;%1&apos;</source>
        <translation>debe ser m (M3/M5) o z (también Z), no &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the robot has no tool point &apos;%1&apos; (it has: %2)</source>
        <translation>el robot no tiene el punto de herramienta &apos;%1&apos; (tiene: %2)</translation>
    </message>
    <message>
        <source>must be from -1e6 to 1e6 degrees</source>
        <translation>debe estar entre -1e6 y 1e6 grados</translation>
    </message>
</context>
<context>
    <name>rrr::RobotModel</name>
    <message>
        <source>The robot “%1” cannot be assembled at its home pose.</source>
        <translation>El robot «%1» no se puede ensamblar en su pose inicial.</translation>
    </message>
    <message>
        <source>The pose is not a number.</source>
        <translation>La pose no es un número.</translation>
    </message>
    <message>
        <source>The system had no solution: the pose is not valid.</source>
        <translation>El sistema no tuvo solución: la pose no es válida.</translation>
    </message>
    <message>
        <source>Working mode %1 cannot reach the current pose.</source>
        <translation>El modo de trabajo %1 no alcanza la pose actual.</translation>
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
    <message>
        <source>The edited robot cannot reach the present pose in working mode %1.</source>
        <translation>El robot editado no alcanza la pose actual en el modo de trabajo %1.</translation>
    </message>
    <message>
        <source>The robot has no tool point “%1” (it has %2).</source>
        <translation>El robot no tiene el punto de herramienta «%1» (tiene %2).</translation>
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
        <translation>Traza de P</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Trayectoria</translation>
    </message>
    <message>
        <source>Where the path fails</source>
        <translation>Donde falla la trayectoria</translation>
    </message>
    <message>
        <source>Ink (pen down)</source>
        <translation>Tinta (pluma abajo)</translation>
    </message>
    <message>
        <source>Platform seen by the camera</source>
        <translation>Plataforma vista por la cámara</translation>
    </message>
</context>
<context>
    <name>rrr::RobotView</name>
    <message>
        <source>Drag P to move the platform, the arrow tip to turn it, a crank tip to turn that crank, a waypoint square to move it.
A drawing: drag it to move it, a corner to scale it, the round knob to turn it (Shift: in 15° steps).
Wheel: zoom · Shift+wheel: turn the platform · drag empty space: pan</source>
        <translation>Arrastre P para mover la plataforma, la punta de la flecha para girarla, la punta de una manivela para girar esa manivela, el cuadrado de un punto de paso para moverlo.
Un dibujo: arrástrelo para moverlo, una esquina para escalarlo, el botón redondo para girarlo (Mayús: de 15° en 15°).
Rueda: zoom · Mayús+rueda: girar la plataforma · arrastrar el fondo: desplazar</translation>
    </message>
</context>
<context>
    <name>rrr::Session</name>
    <message>
        <source>pose: the robot “%1” cannot reach (%2, %3, %4°) in working mode %5</source>
        <translation>pose: el robot «%1» no alcanza (%2, %3, %4°) en el modo de trabajo %5</translation>
    </message>
    <message>
        <source>pose: not a number</source>
        <translation>pose: no es un número</translation>
    </message>
    <message>
        <source>tool: the robot has no tool point “%1”</source>
        <translation>tool: el robot no tiene el punto de herramienta «%1»</translation>
    </message>
</context>
<context>
    <name>rrr::ShortcutsWindow</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Atajos de teclado</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Teclas</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Acción</translation>
    </message>
</context>
<context>
    <name>rrr::VideoExport</name>
    <message>
        <source>The video size %1×%2 must be even numbers of pixels from %3 to %4.</source>
        <translation>El tamaño del video %1×%2 debe ser un número par de píxeles de %3 a %4.</translation>
    </message>
    <message>
        <source>The frame rate %1 is outside 1…%2 frames per second.</source>
        <translation>%1 cuadros por segundo está fuera de 1…%2.</translation>
    </message>
    <message>
        <source>There is no path to export.</source>
        <translation>No hay trayectoria que exportar.</translation>
    </message>
    <message>
        <source>The path fails its check, so it is not exported. %1</source>
        <translation>La trayectoria no pasa la comprobación, así que no se exporta. %1</translation>
    </message>
    <message>
        <source>There is no trajectory to export.</source>
        <translation>No hay trayectoria que exportar.</translation>
    </message>
    <message>
        <source>%1 · t = %2 s of %3 s · P = (%4, %5) %6 · θ_pot = %7 · %8</source>
        <translation>%1 · t = %2 s de %3 s · P = (%4, %5) %6 · θ_pot = %7 · %8</translation>
    </message>
    <message>
        <source>The video is already open.</source>
        <translation>El video ya está abierto.</translation>
    </message>
    <message>
        <source>The video would have %1 frames, more than %2: lower the frame rate.</source>
        <translation>El video tendría %1 cuadros, más de %2: baje los cuadros por segundo.</translation>
    </message>
    <message>
        <source>“%1” is neither an .mp4 nor an .avi file.</source>
        <translation>«%1» no es un archivo .mp4 ni .avi.</translation>
    </message>
    <message>
        <source>The folder of “%1” does not exist.</source>
        <translation>La carpeta de «%1» no existe.</translation>
    </message>
    <message>
        <source>Cannot write the video “%1”: no video writer opens it.</source>
        <translation>No se puede escribir el video «%1»: ningún codificador de video lo abre.</translation>
    </message>
    <message>
        <source>The video is not open.</source>
        <translation>El video no está abierto.</translation>
    </message>
    <message>
        <source>Cannot encode frame %1 of “%2”: %3</source>
        <translation>No se puede codificar el cuadro %1 de «%2»: %3</translation>
    </message>
    <message>
        <source>Only %1 of %2 frames were written.</source>
        <translation>Solo se escribieron %1 de %2 cuadros.</translation>
    </message>
    <message>
        <source>The video “%1” did not read back: %2</source>
        <translation>El video «%1» no se pudo releer: %2</translation>
    </message>
    <message>
        <source>it does not open.</source>
        <translation>no se abre.</translation>
    </message>
    <message>
        <source>%1 frames instead of %2.</source>
        <translation>%1 cuadros en lugar de %2.</translation>
    </message>
    <message>
        <source>its first frame is not a %1×%2 picture.</source>
        <translation>su primer cuadro no es una imagen de %1×%2.</translation>
    </message>
    <message>
        <source>its last frame does not decode.</source>
        <translation>su último cuadro no se decodifica.</translation>
    </message>
</context>
<context>
    <name>rrr::VideoExportDialog</name>
    <message>
        <source>Export video</source>
        <translation>Exportar video</translation>
    </message>
    <message>
        <source>.mp4 (MPEG-4) or .avi (Motion JPEG)</source>
        <translation>.mp4 (MPEG-4) o .avi (Motion JPEG)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Archivo</translation>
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
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>Cuadros por segundo</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Cuadrícula</translation>
    </message>
    <message>
        <source>Legend</source>
        <translation>Leyenda</translation>
    </message>
    <message>
        <source>Other assembly modes</source>
        <translation>Otros modos de ensamble</translation>
    </message>
    <message>
        <source>Workspace</source>
        <translation>Espacio de trabajo</translation>
    </message>
    <message>
        <source>Trace of P</source>
        <translation>Traza de P</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Trayectoria</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Capas</translation>
    </message>
    <message>
        <source>MP4 video (*.mp4);;AVI, Motion JPEG (*.avi)</source>
        <translation>Video MP4 (*.mp4);;AVI, Motion JPEG (*.avi)</translation>
    </message>
    <message>
        <source>%1 frames for %2 s of path</source>
        <translation>%1 cuadros para %2 s de trayectoria</translation>
    </message>
    <message>
        <source>Ink (pen down)</source>
        <translation>Tinta (pluma abajo)</translation>
    </message>
    <message>
        <source>; frames of %1 × %2 px (even sides)</source>
        <translation>; cuadros de %1 × %2 px (lados pares)</translation>
    </message>
</context>
<context>
    <name>rrr::VideoExportJob</name>
    <message>
        <source>Writing %1…</source>
        <translation>Escribiendo %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Export video</source>
        <translation>Exportar video</translation>
    </message>
    <message>
        <source>The path changed during the export; the video was not written.</source>
        <translation>La trayectoria cambió durante la exportación; no se escribió el video.</translation>
    </message>
    <message>
        <source>The export is already running.</source>
        <translation>La exportación ya está en curso.</translation>
    </message>
    <message>
        <source>Reading %1 back…</source>
        <translation>Releyendo %1…</translation>
    </message>
    <message>
        <source>Wrote %1: %2 frames, %3×%4 at %5 fps (read back).</source>
        <translation>Se escribió %1: %2 cuadros, %3×%4 a %5 fps (releído).</translation>
    </message>
    <message>
        <source>No MP4 writer opened, so it is Motion JPEG in AVI.</source>
        <translation>No se abrió ningún codificador MP4, así que es Motion JPEG en AVI.</translation>
    </message>
    <message>
        <source>The video export was cancelled; no file was left.</source>
        <translation>Se canceló la exportación del video; no quedó ningún archivo.</translation>
    </message>
</context>
<context>
    <name>rrr::ViewHint</name>
    <message>
        <source>Do not show this hint again</source>
        <translation>No volver a mostrar esta ayuda</translation>
    </message>
    <message>
        <source>&lt;b&gt;P&lt;/b&gt;</source>
        <translation>&lt;b&gt;P&lt;/b&gt;</translation>
    </message>
    <message>
        <source>the tool point &lt;b&gt;%1&lt;/b&gt;</source>
        <translation>el punto de herramienta &lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Drag %1 to move the platform, the &lt;b&gt;round handle&lt;/b&gt; to turn it, a &lt;b&gt;crank tip&lt;/b&gt; to turn that crank. Wheel: zoom; Shift+wheel: turn.</source>
        <translation>Arrastre %1 para mover la plataforma, el &lt;b&gt;asa redonda&lt;/b&gt; para girarla, la &lt;b&gt;punta de una manivela&lt;/b&gt; para girar esa manivela. Rueda: zoom; Mayús+rueda: girar.</translation>
    </message>
</context>
<context>
    <name>rrr::control::MachineController</name>
    <message>
        <source>%1 % of the way (cranks %2°, %3°, %4°)</source>
        <translation>%1 % del recorrido (manivelas %2°, %3°, %4°)</translation>
    </message>
    <message>
        <source>the platform would lose its assembly branch at %1</source>
        <translation>la plataforma perdería su rama de ensamble al %1</translation>
    </message>
    <message>
        <source>it would come within the type II (platform) singularity threshold at %1</source>
        <translation>entraría en el umbral de la singularidad de tipo II (de la plataforma) al %1</translation>
    </message>
    <message>
        <source>chain %1 would pass a type I singularity (change working mode) at %2</source>
        <translation>la cadena %1 pasaría por una singularidad de tipo I (cambio de modo de trabajo) al %2</translation>
    </message>
    <message>
        <source>crank %1 would leave its soft limits at %2</source>
        <translation>la manivela %1 saldría de sus límites por software al %2</translation>
    </message>
    <message>
        <source>the target pose is out of reach in the present working mode</source>
        <translation>la pose de destino está fuera de alcance en el modo de trabajo actual</translation>
    </message>
    <message>
        <source>the crank path would arrive in another assembly mode, not at the target pose</source>
        <translation>el recorrido de las manivelas llegaría a otro modo de ensamble, no a la pose de destino</translation>
    </message>
    <message>
        <source>the machine&apos;s cranks and the target do not make a valid move</source>
        <translation>las manivelas de la máquina y el destino no forman un movimiento válido</translation>
    </message>
    <message>
        <source>the machine is not connected</source>
        <translation>la máquina no está conectada</translation>
    </message>
    <message>
        <source>The controller has just started (an Arduino restarts when its port opens): its position is not known. Set zero or home before absolute moves.</source>
        <translation>El controlador acaba de arrancar (un Arduino se reinicia al abrir su puerto): su posición es desconocida. Fije el cero o vaya a origen antes de movimientos absolutos.</translation>
    </message>
    <message>
        <source>Cannot keep the machine state: %1</source>
        <translation>No se puede guardar el estado de la máquina: %1</translation>
    </message>
    <message>
        <source>Position lost: %1</source>
        <translation>Posición perdida: %1</translation>
    </message>
    <message>
        <source>the E-stop is latched: clear it before moving the machine</source>
        <translation>el paro de emergencia está activo: libérelo antes de mover la máquina</translation>
    </message>
    <message>
        <source>the machine&apos;s position is not known (it restarted or was reset): set zero or home first</source>
        <translation>la posición de la máquina es desconocida (arrancó de nuevo o se reinició): fije el cero o vaya a origen primero</translation>
    </message>
    <message>
        <source>the jog must be a finite angle</source>
        <translation>el movimiento debe ser un ángulo finito</translation>
    </message>
    <message>
        <source>the speed must be a positive number</source>
        <translation>la velocidad debe ser un número positivo</translation>
    </message>
    <message>
        <source>no such motor: %1</source>
        <translation>no existe el motor: %1</translation>
    </message>
    <message>
        <source>the jog direction must be +1 or -1</source>
        <translation>el sentido del movimiento debe ser +1 o -1</translation>
    </message>
    <message>
        <source>the target angles must be finite</source>
        <translation>los ángulos de destino deben ser finitos</translation>
    </message>
    <message>
        <source>the machine&apos;s cranks do not assemble the robot (set zero first)</source>
        <translation>con las manivelas de la máquina el robot no cierra (fije el cero primero)</translation>
    </message>
    <message>
        <source>the zero angles must be finite</source>
        <translation>los ángulos del cero deben ser finitos</translation>
    </message>
    <message>
        <source>the machine is still moving</source>
        <translation>la máquina aún se mueve</translation>
    </message>
    <message>
        <source>a set zero is still waiting for the controller</source>
        <translation>una orden de fijar cero aún espera al controlador</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>paro de emergencia</translation>
    </message>
    <message>
        <source>E-stop cleared; the controller is in alarm: Unlock (or home) before moving</source>
        <translation>Paro de emergencia liberado; el controlador está en alarma: desbloquéelo (o vaya a origen) antes de moverlo</translation>
    </message>
    <message>
        <source>the E-stop is latched: clear it before resuming</source>
        <translation>el paro de emergencia está activo: libérelo antes de reanudar</translation>
    </message>
    <message>
        <source>the E-stop is latched: clear it before homing</source>
        <translation>el paro de emergencia está activo: libérelo antes de ir a origen</translation>
    </message>
    <message>
        <source>the move to the path&apos;s start: %1</source>
        <translation>el movimiento al inicio de la trayectoria: %1</translation>
    </message>
    <message>
        <source>run cancelled before the path started</source>
        <translation>ejecución cancelada antes de empezar la trayectoria</translation>
    </message>
    <message>
        <source>the machine reported the run done but is not idle at its last point</source>
        <translation>la máquina dio la ejecución por terminada pero no está en reposo en su último punto</translation>
    </message>
    <message>
        <source>the trajectory has fewer than two samples</source>
        <translation>la trayectoria tiene menos de dos muestras</translation>
    </message>
    <message>
        <source>the segment length must be above 0 and at most 10 s</source>
        <translation>la duración de los segmentos debe ser mayor que 0 y de 10 s como máximo</translation>
    </message>
    <message>
        <source>the trajectory is not solved at %1 s (check the path first)</source>
        <translation>la trayectoria no tiene solución a %1 s (verifique primero la trayectoria)</translation>
    </message>
    <message>
        <source>the trajectory&apos;s samples are not finite or not in time order</source>
        <translation>las muestras de la trayectoria no son finitas o no están en orden temporal</translation>
    </message>
    <message>
        <source>the path moves no motor by a step</source>
        <translation>la trayectoria no mueve ningún motor ni un paso</translation>
    </message>
    <message>
        <source>at %1 s of the path: %2</source>
        <translation>a %1 s de la trayectoria: %2</translation>
    </message>
    <message>
        <source>a path run started</source>
        <translation>empezó la ejecución de una trayectoria</translation>
    </message>
    <message>
        <source>the machine is at the path&apos;s first cranks but in another assembly mode</source>
        <translation>la máquina está en las primeras manivelas de la trayectoria pero en otro modo de ensamble</translation>
    </message>
    <message>
        <source>the move to the path&apos;s start is refused: %1</source>
        <translation>se rechaza el movimiento al inicio de la trayectoria: %1</translation>
    </message>
    <message>
        <source>the move to the path&apos;s start would arrive in another assembly mode, not at the path&apos;s first pose</source>
        <translation>el movimiento al inicio de la trayectoria llegaría a otro modo de ensamble, no a la primera pose de la trayectoria</translation>
    </message>
    <message>
        <source>path segment %1</source>
        <translation>segmento %1 de la trayectoria</translation>
    </message>
    <message>
        <source>, line %1</source>
        <translation>, línea %1</translation>
    </message>
    <message>
        <source>%1 (at %2, %3 s into the run)</source>
        <translation>%1 (en el %2, a %3 s de la ejecución)</translation>
    </message>
    <message>
        <source>; the pen goes up with the E-stop</source>
        <translation>; la pluma sube con el paro de emergencia</translation>
    </message>
    <message>
        <source>; the pen is still down</source>
        <translation>; la pluma sigue abajo</translation>
    </message>
    <message>
        <source>; the pen&apos;s state is not known (the machine could not be told to lift it)</source>
        <translation>; no se sabe el estado de la pluma (no se pudo ordenar a la máquina que la levantara)</translation>
    </message>
    <message>
        <source>%1: first start, at the home cranks (%2°, %3°, %4°) and zeroed; it is kept as it is left from now on, until it is started afresh</source>
        <translation>%1: primer arranque, en las manivelas de origen (%2°, %3°, %4°) y con el cero fijado; desde ahora se conserva tal como se deje, hasta que empiece de nuevo</translation>
    </message>
    <message>
        <source>only the simulated machine can start afresh: real motors stand where they are</source>
        <translation>solo la máquina simulada puede empezar de nuevo: los motores reales están donde están</translation>
    </message>
    <message>
        <source>cannot forget the kept state: %1</source>
        <translation>no se puede olvidar el estado guardado: %1</translation>
    </message>
    <message>
        <source>%1: started afresh; it stands at the home cranks, zeroed, when it connects</source>
        <translation>%1: empieza de nuevo; al conectarse estará en las manivelas de origen, con el cero fijado</translation>
    </message>
</context>
<context>
    <name>rrr::control::MachineLog</name>
    <message>
        <source>cannot write the machine log %1: %2; the machine goes on, unlogged</source>
        <translation>no se puede escribir el registro de la máquina %1: %2; la máquina sigue, sin registro</translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation>no se puede crear la carpeta %1</translation>
    </message>
    <message>
        <source>cannot rotate it to %1</source>
        <translation>no se puede rotar a %1</translation>
    </message>
</context>
<context>
    <name>rrr::control::MachineMemoryStore</name>
    <message>
        <source>ignoring %1: %2</source>
        <translation>se ignora %1: %2</translation>
    </message>
    <message>
        <source>not a regular file</source>
        <translation>no es un archivo normal</translation>
    </message>
    <message>
        <source>larger than %1 bytes</source>
        <translation>ocupa más de %1 bytes</translation>
    </message>
    <message>
        <source>not JSON (%1)</source>
        <translation>no es JSON (%1)</translation>
    </message>
    <message>
        <source>it belongs to another machine</source>
        <translation>pertenece a otra máquina</translation>
    </message>
    <message>
        <source>commanded_deg must be three finite numbers</source>
        <translation>commanded_deg debe ser tres números finitos</translation>
    </message>
    <message>
        <source>reported_steps must be three integers</source>
        <translation>reported_steps debe ser tres enteros</translation>
    </message>
    <message>
        <source>zeroed and estop must be true or false</source>
        <translation>zeroed y estop deben ser true o false</translation>
    </message>
    <message>
        <source>cannot create %1</source>
        <translation>no se puede crear %1</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>no se puede escribir %1: %2</translation>
    </message>
    <message>
        <source>%1 did not read back as written%2</source>
        <translation>%1 no se leyó igual que se escribió%2</translation>
    </message>
    <message>
        <source>cannot remove %1: %2</source>
        <translation>no se puede borrar %1: %2</translation>
    </message>
</context>
<context>
    <name>rrr::control::MachineSession</name>
    <message>
        <source>M%1: %2</source>
        <translation>M%1: %2</translation>
    </message>
    <message>
        <source>no parallel port device given</source>
        <translation>no se indicó el dispositivo del puerto paralelo</translation>
    </message>
</context>
<context>
    <name>rrr::drive</name>
    <message>
        <source>M%1: %2° is below the soft limit %3°</source>
        <translation>M%1: %2° está por debajo del límite por software %3°</translation>
    </message>
    <message>
        <source>M%1: %2° is above the soft limit %3°</source>
        <translation>M%1: %2° está por encima del límite por software %3°</translation>
    </message>
</context>
<context>
    <name>rrr::drive::GrblLink</name>
    <message>
        <source>no serial port given</source>
        <translation>no se indicó un puerto serie</translation>
    </message>
    <message>
        <source> (add the user to the &apos;dialout&apos; group)</source>
        <translation> (agregue el usuario al grupo «dialout»)</translation>
    </message>
    <message>
        <source>no such device</source>
        <translation>no existe el dispositivo</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>no se puede abrir %1: %2</translation>
    </message>
    <message>
        <source>cannot set up %1 at %2 baud: %3</source>
        <translation>no se puede configurar %1 a %2 baudios: %3</translation>
    </message>
    <message>
        <source>cannot read the line settings of %1 to keep DTR</source>
        <translation>no se pueden leer los ajustes de línea de %1 para mantener DTR</translation>
    </message>
    <message>
        <source>cannot clear HUPCL on %1 to keep DTR</source>
        <translation>no se puede quitar HUPCL en %1 para mantener DTR</translation>
    </message>
    <message>
        <source>the serial port is not open</source>
        <translation>el puerto serie no está abierto</translation>
    </message>
    <message>
        <source>not a single command line</source>
        <translation>no es una sola línea de orden</translation>
    </message>
    <message>
        <source>command too long for GRBL (%1 characters, at most %2): %3</source>
        <translation>orden demasiado larga para GRBL (%1 caracteres, como máximo %2): %3</translation>
    </message>
    <message>
        <source>write failed: %1</source>
        <translation>falló la escritura: %1</translation>
    </message>
    <message>
        <source>unexpected data without line ends</source>
        <translation>datos inesperados sin fin de línea</translation>
    </message>
    <message>
        <source>serial port error</source>
        <translation>error del puerto serie</translation>
    </message>
    <message>
        <source>no answer for %1 ms</source>
        <translation>sin respuesta durante %1 ms</translation>
    </message>
    <message>
        <source>no valid answer for %1 ms (last line: &quot;%2&quot;)</source>
        <translation>sin respuesta válida durante %1 ms (última línea: &quot;%2&quot;)</translation>
    </message>
    <message>
        <source>writes to %1 are not going out</source>
        <translation>las escrituras a %1 no salen</translation>
    </message>
    <message>
        <source>the serial port %1 failed (cable pulled or device gone)</source>
        <translation>falló el puerto serie %1 (cable desconectado o dispositivo ausente)</translation>
    </message>
    <message>
        <source>no valid answer for %1 ms (%2 bytes that are not GRBL lines)</source>
        <translation>ninguna respuesta válida en %1 ms (%2 bytes que no son líneas de GRBL)</translation>
    </message>
</context>
<context>
    <name>rrr::drive::GrblMachine</name>
    <message>
        <source>the settings are being read already</source>
        <translation>ya se están leyendo los ajustes</translation>
    </message>
    <message>
        <source>GRBL reports its settings only when idle</source>
        <translation>GRBL informa de sus ajustes sólo en reposo</translation>
    </message>
    <message>
        <source>GRBL on %1</source>
        <translation>GRBL en %1</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>desconectada</translation>
    </message>
    <message>
        <source>Machine lost: %1</source>
        <translation>Máquina perdida: %1</translation>
    </message>
    <message>
        <source>Unreadable status report: %1</source>
        <translation>Informe de estado ilegible: %1</translation>
    </message>
    <message>
        <source>Alarm %1: %2</source>
        <translation>Alarma %1: %2</translation>
    </message>
    <message>
        <source>controller reset</source>
        <translation>controlador reiniciado</translation>
    </message>
    <message>
        <source>no GRBL banner from %1 (wrong port or baud rate?)</source>
        <translation>no llegó el saludo de GRBL desde %1 (¿puerto o velocidad equivocados?)</translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation>No se puede conectar: %1</translation>
    </message>
    <message>
        <source>GRBL error %1: %2</source>
        <translation>Error de GRBL %1: %2</translation>
    </message>
    <message>
        <source>GRBL error %1: %2 (in &quot;%3&quot;)</source>
        <translation>Error de GRBL %1: %2 (en &quot;%3&quot;)</translation>
    </message>
    <message>
        <source>jog cancelled</source>
        <translation>movimiento cancelado</translation>
    </message>
    <message>
        <source>the machine is not connected</source>
        <translation>la máquina no está conectada</translation>
    </message>
    <message>
        <source>GRBL takes settings only when idle</source>
        <translation>GRBL acepta ajustes solo en reposo</translation>
    </message>
    <message>
        <source>jog cancel, feed hold and soft reset sent, but GRBL did not restart</source>
        <translation>se enviaron cancelación de movimiento, pausa de avance y reinicio por software, pero GRBL no se reinició</translation>
    </message>
    <message>
        <source>the controller was reset or lost</source>
        <translation>el controlador se reinició o se perdió</translation>
    </message>
    <message>
        <source>Not sent: %1</source>
        <translation>No enviado: %1</translation>
    </message>
    <message>
        <source>unreadable status reports (%1 in a row; last: &quot;%2&quot;)</source>
        <translation>informes de estado ilegibles (%1 seguidos; el último: &quot;%2&quot;)</translation>
    </message>
    <message>
        <source>the controller sends lines that are not GRBL (last: &quot;%1&quot;)</source>
        <translation>el controlador envía líneas que no son de GRBL (la última: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>the controller restarted (reset banner): the position is lost; set zero or home</source>
        <translation>el controlador arrancó de nuevo (saludo de reinicio): la posición se perdió; fije el cero o vaya a origen</translation>
    </message>
    <message>
        <source>jog cancel, feed hold and soft reset done: nothing queued can resume</source>
        <translation>cancelación de movimiento, pausa de avance y reinicio por software hechos: nada de lo pendiente puede reanudarse</translation>
    </message>
    <message>
        <source>the controller acknowledges lines it was never sent (%1 unexpected &quot;ok&quot;)</source>
        <translation>el controlador confirma líneas que nunca se le enviaron (%1 &quot;ok&quot; inesperados)</translation>
    </message>
    <message>
        <source>Homing done</source>
        <translation>Búsqueda de origen terminada</translation>
    </message>
    <message>
        <source>Unlocked</source>
        <translation>Desbloqueada</translation>
    </message>
    <message>
        <source>Not in alarm: nothing to unlock</source>
        <translation>No está en alarma: nada que desbloquear</translation>
    </message>
    <message>
        <source>after set zero the controller reports %1 steps, not %2</source>
        <translation>tras fijar el cero el controlador informa %1 pasos, no %2</translation>
    </message>
    <message>
        <source>the move ended in state %1 at %2 steps</source>
        <translation>el movimiento terminó en el estado %1 en %2 pasos</translation>
    </message>
    <message>
        <source>the controller is idle at %1 steps, not at the target %2: it took the command but did not move there</source>
        <translation>el controlador está en reposo en %1 pasos, no en el destino %2: aceptó la orden pero no llegó allí</translation>
    </message>
    <message>
        <source>the controller reports %1 at the target but never finishes</source>
        <translation>el controlador informa %1 en el destino pero nunca termina</translation>
    </message>
    <message>
        <source> (jog cancel and feed hold sent)</source>
        <translation> (se enviaron cancelación de movimiento y pausa de avance)</translation>
    </message>
    <message>
        <source>the controller is not ready</source>
        <translation>el controlador no está listo</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>paro de emergencia</translation>
    </message>
    <message>
        <source>Emergency stop: jog cancel and feed hold sent; soft reset follows</source>
        <translation>Paro de emergencia: se enviaron cancelación de movimiento y pausa de avance; sigue el reinicio por software</translation>
    </message>
    <message>
        <source>Soft reset sent</source>
        <translation>Reinicio por software enviado</translation>
    </message>
    <message>
        <source>Cannot home: %1</source>
        <translation>No se puede ir a origen: %1</translation>
    </message>
    <message>
        <source>Cannot unlock: %1</source>
        <translation>No se puede desbloquear: %1</translation>
    </message>
    <message>
        <source>a set zero is already waiting for the controller</source>
        <translation>ya hay una orden de fijar cero esperando al controlador</translation>
    </message>
    <message>
        <source> (feed hold and soft reset sent, but GRBL did not restart)</source>
        <translation> (se enviaron pausa de avance y reinicio por software, pero GRBL no se reinició)</translation>
    </message>
    <message>
        <source>GRBL refused run segment %1 of %2 (&quot;%3&quot;): %4</source>
        <translation>GRBL rechazó el segmento %1 de %2 de la ejecución («%3»): %4</translation>
    </message>
    <message>
        <source>run segment %1 does not fit a GRBL line: %2</source>
        <translation>el segmento %1 de la ejecución no cabe en una línea de GRBL: %2</translation>
    </message>
    <message>
        <source>run cancelled</source>
        <translation>ejecución cancelada</translation>
    </message>
    <message>
        <source>GRBL refused the pen command %1 at run segment %2: %3</source>
        <translation>GRBL rechazó la orden de pluma %1 en el segmento %2 de la ejecución: %3</translation>
    </message>
    <message>
        <source>GRBL refused the pen&apos;s settle dwell at run segment %1: %2</source>
        <translation>GRBL rechazó la espera de asentamiento de la pluma en el segmento %1 de la trayectoria: %2</translation>
    </message>
    <message>
        <source>GRBL refused to lift the pen before the move, so nothing moved: %1</source>
        <translation>GRBL rechazó levantar la pluma antes del movimiento, así que nada se movió: %1</translation>
    </message>
    <message>
        <source>%1 (after the drive&apos;s own soft reset)</source>
        <translation>%1 (tras el reinicio por software del propio accionamiento)</translation>
    </message>
    <message>
        <source>; stopped with feed hold and soft reset, which left GRBL in alarm 3 (unlock before moving)</source>
        <translation>; detenido con pausa de avance y reinicio por software, que dejó a GRBL en alarma 3 (desbloquee antes de mover)</translation>
    </message>
    <message>
        <source>; stopped with feed hold and soft reset</source>
        <translation>; detenido con pausa de avance y reinicio por software</translation>
    </message>
    <message>
        <source>no progress for %1 s in %2 at %3 steps (target %4)</source>
        <translation>sin avance durante %1 s en %2 en %3 pasos (destino %4)</translation>
    </message>
</context>
<context>
    <name>rrr::drive::GrblSettings</name>
    <message>
        <source>the pen&apos;s settle time must be 0 to %1 s</source>
        <translation>el tiempo de asentamiento de la pluma debe ser de 0 a %1 s</translation>
    </message>
</context>
<context>
    <name>rrr::drive::Machine</name>
    <message>
        <source>the machine is not connected</source>
        <translation>la máquina no está conectada</translation>
    </message>
    <message>
        <source>the machine is in alarm: unlock or home it first</source>
        <translation>la máquina está en alarma: desbloquéela o llévela a origen primero</translation>
    </message>
    <message>
        <source>the machine is in feed hold: resume or reset it first</source>
        <translation>la máquina está en pausa de avance: reanude o reiníciela primero</translation>
    </message>
    <message>
        <source>the safety door is open</source>
        <translation>la puerta de seguridad está abierta</translation>
    </message>
    <message>
        <source>the machine is still moving</source>
        <translation>la máquina aún se mueve</translation>
    </message>
    <message>
        <source>the machine is busy (%1)</source>
        <translation>la máquina está ocupada (%1)</translation>
    </message>
    <message>
        <source>the speed must be a positive number</source>
        <translation>la velocidad debe ser un número positivo</translation>
    </message>
    <message>
        <source>no such motor: %1</source>
        <translation>no existe el motor: %1</translation>
    </message>
    <message>
        <source>the jog direction must be +1 or -1</source>
        <translation>el sentido del movimiento debe ser +1 o -1</translation>
    </message>
    <message>
        <source>M%1 is at its soft limit</source>
        <translation>M%1 está en su límite por software</translation>
    </message>
    <message>
        <source>the machine did not finish the move within %1 s</source>
        <translation>la máquina no terminó el movimiento en %1 s</translation>
    </message>
    <message>
        <source>this machine cannot run a trajectory</source>
        <translation>esta máquina no puede ejecutar una trayectoria</translation>
    </message>
    <message>
        <source>the trajectory has no segment to run</source>
        <translation>la trayectoria no tiene ningún segmento que ejecutar</translation>
    </message>
    <message>
        <source>the machine is not at the trajectory&apos;s first point</source>
        <translation>la máquina no está en el primer punto de la trayectoria</translation>
    </message>
    <message>
        <source>the trajectory&apos;s times must increase (knot %1)</source>
        <translation>los tiempos de la trayectoria deben crecer (nodo %1)</translation>
    </message>
    <message>
        <source>at %1 s of the trajectory: %2</source>
        <translation>a %1 s de la trayectoria: %2</translation>
    </message>
</context>
<context>
    <name>rrr::drive::MotorSettings</name>
    <message>
        <source>steps/rev must be between 1 and 100000</source>
        <translation>los pasos/vuelta deben estar entre 1 y 100000</translation>
    </message>
    <message>
        <source>microsteps must be between 1 and 256</source>
        <translation>los micropasos deben estar entre 1 y 256</translation>
    </message>
    <message>
        <source>gear ratio must be a positive number</source>
        <translation>la relación de engranes debe ser un número positivo</translation>
    </message>
    <message>
        <source>soft limits must be finite with min &lt; max</source>
        <translation>los límites por software deben ser finitos con mín &lt; máx</translation>
    </message>
    <message>
        <source>max speed must be positive</source>
        <translation>la velocidad máxima debe ser positiva</translation>
    </message>
    <message>
        <source>acceleration must be positive</source>
        <translation>la aceleración debe ser positiva</translation>
    </message>
</context>
<context>
    <name>rrr::drive::ParportConfig</name>
    <message>
        <source>step timings must not be negative</source>
        <translation>los tiempos de paso no pueden ser negativos</translation>
    </message>
    <message>
        <source>step timings must be at most 10 ms</source>
        <translation>los tiempos de paso deben ser de 10 ms como máximo</translation>
    </message>
    <message>
        <source>the pen&apos;s settle time must be 0 to 5 s</source>
        <translation>el tiempo de asentamiento de la pluma debe ser de 0 a 5 s</translation>
    </message>
    <message>
        <source>M%1 step</source>
        <translation>M%1 paso</translation>
    </message>
    <message>
        <source>M%1 direction</source>
        <translation>M%1 dirección</translation>
    </message>
    <message>
        <source>M%1 phase %2</source>
        <translation>M%1 fase %2</translation>
    </message>
    <message>
        <source>pen</source>
        <translation>pluma</translation>
    </message>
    <message>
        <source>%1: no such pin</source>
        <translation>%1: no existe ese pin</translation>
    </message>
    <message>
        <source>%1: pin %2 is used twice</source>
        <translation>%1: el pin %2 se usa dos veces</translation>
    </message>
</context>
<context>
    <name>rrr::drive::ParportMachine</name>
    <message>
        <source>Parallel port %1</source>
        <translation>Puerto paralelo %1</translation>
    </message>
    <message>
        <source>Cannot open the parallel port: %1</source>
        <translation>No se puede abrir el puerto paralelo: %1</translation>
    </message>
    <message>
        <source>Step generator: %1</source>
        <translation>Generador de pasos: %1</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>desconectada</translation>
    </message>
    <message>
        <source>the step generator is busy</source>
        <translation>el generador de pasos está ocupado</translation>
    </message>
    <message>
        <source>Step timing: %1 edges, lateness median %2 µs, p99 %3 µs</source>
        <translation>Temporización de pasos: %1 flancos, retraso mediano %2 µs, p99 %3 µs</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>paro de emergencia</translation>
    </message>
    <message>
        <source>reset</source>
        <translation>reinicio</translation>
    </message>
    <message>
        <source>The parallel port drive has no homing switches: use Set zero at a known pose</source>
        <translation>El accionamiento por puerto paralelo no tiene interruptores de origen: use Fijar cero en una pose conocida</translation>
    </message>
    <message>
        <source>jog cancelled</source>
        <translation>movimiento cancelado</translation>
    </message>
    <message>
        <source>the step generator stopped short of the target</source>
        <translation>el generador de pasos se detuvo antes del destino</translation>
    </message>
    <message>
        <source>step outputs idle</source>
        <translation>salidas de pasos en reposo</translation>
    </message>
    <message>
        <source>Reset: pulses stopped, nothing queued</source>
        <translation>Reinicio: pulsos detenidos, nada pendiente</translation>
    </message>
    <message>
        <source>The parallel port drive has no alarm lock: nothing to unlock</source>
        <translation>El accionamiento por puerto paralelo no tiene bloqueo por alarma: nada que desbloquear</translation>
    </message>
    <message>
        <source>cannot set zero while the motors move</source>
        <translation>no se puede fijar el cero mientras los motores se mueven</translation>
    </message>
    <message>
        <source>run cancelled</source>
        <translation>ejecución cancelada</translation>
    </message>
    <message>
        <source>the step generator stopped short of the run&apos;s end</source>
        <translation>el generador de pasos se detuvo antes del final de la ejecución</translation>
    </message>
    <message>
        <source>the parallel port failed: %1</source>
        <translation>el puerto paralelo falló: %1</translation>
    </message>
    <message>
        <source>the parallel port failed (%1): the motors&apos; position and the pen are not known; check the port, reconnect and set zero</source>
        <translation>el puerto paralelo falló (%1): no se conocen la posición de los motores ni la pluma; revise el puerto, reconecte y fije el cero</translation>
    </message>
</context>
<context>
    <name>rrr::drive::SimulatedMachine</name>
    <message>
        <source>Simulated machine</source>
        <translation>Máquina simulada</translation>
    </message>
    <message>
        <source>Simulated machine ready</source>
        <translation>Máquina simulada lista</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>desconectada</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>paro de emergencia</translation>
    </message>
    <message>
        <source>reset</source>
        <translation>reinicio</translation>
    </message>
    <message>
        <source>Cannot home: %1</source>
        <translation>No se puede ir a origen: %1</translation>
    </message>
    <message>
        <source>jog cancelled</source>
        <translation>movimiento cancelado</translation>
    </message>
    <message>
        <source>simulated motors stopped</source>
        <translation>motores simulados detenidos</translation>
    </message>
    <message>
        <source>Reset: the motion was dropped</source>
        <translation>Reinicio: se descartó el movimiento</translation>
    </message>
    <message>
        <source>Reset: nothing was queued</source>
        <translation>Reinicio: no había nada pendiente</translation>
    </message>
    <message>
        <source>Unlocked</source>
        <translation>Desbloqueada</translation>
    </message>
    <message>
        <source>Not in alarm: nothing to unlock</source>
        <translation>No está en alarma: nada que desbloquear</translation>
    </message>
    <message>
        <source>cannot set zero while moving</source>
        <translation>no se puede fijar el cero en movimiento</translation>
    </message>
    <message>
        <source>run cancelled</source>
        <translation>ejecución cancelada</translation>
    </message>
    <message>
        <source>Homing cycle done: the simulated motors are at the home cranks (%1°, %2°, %3°)</source>
        <translation>Ciclo de origen terminado: los motores simulados están en las manivelas de origen (%1°, %2°, %3°)</translation>
    </message>
    <message>
        <source>the homing cycle was interrupted by %1: the position is not known</source>
        <translation>el ciclo de origen fue interrumpido por %1: no se conoce la posición</translation>
    </message>
    <message>
        <source>Alarm: %1; home again, or unlock and set zero</source>
        <translation>Alarma: %1; vuelva a ir a origen, o desbloquee y fije el cero</translation>
    </message>
    <message>
        <source>the E-stop</source>
        <translation>el paro de emergencia</translation>
    </message>
    <message>
        <source>a reset</source>
        <translation>un reinicio</translation>
    </message>
    <message>
        <source>Homing cycle: the simulated motors run to the home switches</source>
        <translation>Ciclo de origen: los motores simulados van hacia los interruptores de origen</translation>
    </message>
</context>
<context>
    <name>rrr::drive::grbl</name>
    <message>
        <source>hard limit triggered; position lost, re-home</source>
        <translation>se activó un límite físico; posición perdida, vuelva a origen</translation>
    </message>
    <message>
        <source>soft limit: the target exceeds the machine travel; position kept</source>
        <translation>límite por software: el objetivo excede el recorrido de la máquina; se conserva la posición</translation>
    </message>
    <message>
        <source>reset while in motion; position may be lost, re-home</source>
        <translation>reinicio en movimiento; la posición puede haberse perdido, vuelva a origen</translation>
    </message>
    <message>
        <source>probe fail: probe not in the expected initial state</source>
        <translation>falla de la sonda: la sonda no está en el estado inicial esperado</translation>
    </message>
    <message>
        <source>probe fail: probe did not contact the workpiece</source>
        <translation>falla de la sonda: la sonda no tocó la pieza</translation>
    </message>
    <message>
        <source>homing fail: reset during the homing cycle</source>
        <translation>falla de origen: reinicio durante el ciclo de origen</translation>
    </message>
    <message>
        <source>homing fail: safety door opened during homing</source>
        <translation>falla de origen: se abrió la puerta de seguridad durante el ciclo de origen</translation>
    </message>
    <message>
        <source>homing fail: pull-off did not clear the limit switch</source>
        <translation>falla de origen: el retroceso no liberó el interruptor de límite</translation>
    </message>
    <message>
        <source>homing fail: limit switch not found within the search distance</source>
        <translation>falla de origen: no se encontró el interruptor de límite dentro de la distancia de búsqueda</translation>
    </message>
    <message>
        <source>homing fail: second dual-axis limit switch not found</source>
        <translation>falla de origen: no se encontró el segundo interruptor del eje doble</translation>
    </message>
    <message>
        <source>unknown alarm</source>
        <translation>alarma desconocida</translation>
    </message>
    <message>
        <source>G-code words consist of a letter and a value; letter not found</source>
        <translation>las palabras de código G constan de una letra y un valor; no se encontró la letra</translation>
    </message>
    <message>
        <source>numeric value format is not valid or missing an expected value</source>
        <translation>el formato numérico no es válido o falta un valor esperado</translation>
    </message>
    <message>
        <source>&apos;$&apos; system command was not recognized or supported</source>
        <translation>la orden de sistema &apos;$&apos; no se reconoce o no se admite</translation>
    </message>
    <message>
        <source>negative value received for an expected positive value</source>
        <translation>se recibió un valor negativo donde se esperaba uno positivo</translation>
    </message>
    <message>
        <source>homing cycle is not enabled via settings</source>
        <translation>el ciclo de origen no está habilitado en los ajustes</translation>
    </message>
    <message>
        <source>minimum step pulse time must be greater than 3 µs</source>
        <translation>el tiempo mínimo del pulso de paso debe ser mayor que 3 µs</translation>
    </message>
    <message>
        <source>EEPROM read failed; settings restored to defaults</source>
        <translation>falló la lectura de la EEPROM; ajustes restablecidos a los valores predeterminados</translation>
    </message>
    <message>
        <source>&apos;$&apos; command cannot be used unless GRBL is idle</source>
        <translation>la orden &apos;$&apos; solo puede usarse con GRBL en reposo</translation>
    </message>
    <message>
        <source>G-code locked out during alarm or jog state</source>
        <translation>código G bloqueado durante alarma o movimiento manual</translation>
    </message>
    <message>
        <source>soft limits cannot be enabled without homing also enabled</source>
        <translation>los límites por software no pueden habilitarse sin habilitar también el ciclo de origen</translation>
    </message>
    <message>
        <source>maximum line length exceeded</source>
        <translation>se excedió la longitud máxima de línea</translation>
    </message>
    <message>
        <source>&apos;$&apos; setting value exceeds the maximum step rate supported</source>
        <translation>el valor del ajuste &apos;$&apos; excede la frecuencia de pasos máxima admitida</translation>
    </message>
    <message>
        <source>safety door detected as opened and door state initiated</source>
        <translation>se detectó la puerta de seguridad abierta y se inició el estado de puerta</translation>
    </message>
    <message>
        <source>build info or startup line exceeded the EEPROM line length limit</source>
        <translation>la información de compilación o la línea de inicio excedió el límite de longitud de línea de la EEPROM</translation>
    </message>
    <message>
        <source>jog target exceeds machine travel; command ignored</source>
        <translation>el objetivo del movimiento excede el recorrido de la máquina; orden ignorada</translation>
    </message>
    <message>
        <source>jog command with no &apos;=&apos; or containing prohibited G-code</source>
        <translation>orden de movimiento sin &apos;=&apos; o con código G prohibido</translation>
    </message>
    <message>
        <source>laser mode requires PWM output</source>
        <translation>el modo láser requiere salida PWM</translation>
    </message>
    <message>
        <source>unsupported or invalid G-code command</source>
        <translation>orden de código G no admitida o no válida</translation>
    </message>
    <message>
        <source>more than one G-code command from the same modal group</source>
        <translation>más de una orden de código G del mismo grupo modal</translation>
    </message>
    <message>
        <source>feed rate has not yet been set or is undefined</source>
        <translation>la velocidad de avance aún no se ha fijado o no está definida</translation>
    </message>
    <message>
        <source>G-code command requires an integer value</source>
        <translation>la orden de código G requiere un valor entero</translation>
    </message>
    <message>
        <source>more than one G-code command that requires axis words</source>
        <translation>más de una orden de código G que requiere palabras de eje</translation>
    </message>
    <message>
        <source>repeated G-code word</source>
        <translation>palabra de código G repetida</translation>
    </message>
    <message>
        <source>no axis words found in a command that requires them</source>
        <translation>no se encontraron palabras de eje en una orden que las requiere</translation>
    </message>
    <message>
        <source>line number value is invalid</source>
        <translation>el número de línea no es válido</translation>
    </message>
    <message>
        <source>G-code command is missing a required value word</source>
        <translation>a la orden de código G le falta una palabra de valor requerida</translation>
    </message>
    <message>
        <source>G59.x work coordinate systems are not supported</source>
        <translation>no se admiten los sistemas de coordenadas de trabajo G59.x</translation>
    </message>
    <message>
        <source>G53 only allowed with G0 and G1 motion modes</source>
        <translation>G53 solo se permite con los modos de movimiento G0 y G1</translation>
    </message>
    <message>
        <source>axis words found in a command that does not use them</source>
        <translation>se encontraron palabras de eje en una orden que no las usa</translation>
    </message>
    <message>
        <source>G2/G3 arcs need at least one in-plane axis word</source>
        <translation>los arcos G2/G3 necesitan al menos una palabra de eje en el plano</translation>
    </message>
    <message>
        <source>motion command target is invalid</source>
        <translation>el objetivo de la orden de movimiento no es válido</translation>
    </message>
    <message>
        <source>arc radius value is invalid</source>
        <translation>el valor del radio del arco no es válido</translation>
    </message>
    <message>
        <source>G2/G3 arcs need at least one in-plane offset word</source>
        <translation>los arcos G2/G3 necesitan al menos una palabra de desplazamiento en el plano</translation>
    </message>
    <message>
        <source>unused value words found in block</source>
        <translation>se encontraron palabras de valor sin usar en el bloque</translation>
    </message>
    <message>
        <source>G43.1 tool length offset is not assigned to the configured axis</source>
        <translation>la compensación de longitud de herramienta G43.1 no está asignada al eje configurado</translation>
    </message>
    <message>
        <source>tool number greater than the maximum supported value</source>
        <translation>número de herramienta mayor que el máximo admitido</translation>
    </message>
    <message>
        <source>unknown error</source>
        <translation>error desconocido</translation>
    </message>
</context>
<context>
    <name>rrr::panel</name>
    <message>
        <source>program units</source>
        <translation>unidades del programa</translation>
    </message>
    <message>
        <source>%1 to %2%3</source>
        <translation>de %1 a %2%3</translation>
    </message>
    <message>
        <source>Range: %1</source>
        <translation>Intervalo: %1</translation>
    </message>
    <message>
        <source>%1 (range %2)</source>
        <translation>%1 (intervalo: %2)</translation>
    </message>
</context>
<context>
    <name>rrr::studio::MainWindow</name>
    <message>
        <source>E-stop latched</source>
        <translation>Paro enclavado</translation>
    </message>
    <message>
        <source>Every motion is refused until Clear E-stop in the Machine panel.</source>
        <translation>Se rechaza todo movimiento hasta Liberar paro en el panel Máquina.</translation>
    </message>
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
        <translation>Pose de &amp;inicio</translation>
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
        <translation>&amp;Traza de P</translation>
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
        <translation>&amp;Borrar traza</translation>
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
        <source>Open robot</source>
        <translation>Abrir robot</translation>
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
    <message>
        <source>%1

The robot “%2” is shown instead.</source>
        <translation>%1

En su lugar se muestra el robot «%2».</translation>
    </message>
    <message>
        <source>The robot asked for could not be opened; see the message.</source>
        <translation>No se pudo abrir el robot pedido; vea el mensaje.</translation>
    </message>
    <message>
        <source>P = (%1, %2) %3 &amp;nbsp; θ&lt;sub&gt;pot&lt;/sub&gt; = %4°</source>
        <translation>P = (%1, %2) %3 &amp;nbsp; θ&lt;sub&gt;pot&lt;/sub&gt; = %4°</translation>
    </message>
    <message>
        <source>The command line asked for something the robot cannot do:
%1

The robot is shown as it was instead.</source>
        <translation>La línea de órdenes pidió algo que el robot no puede hacer:
%1

En su lugar se muestra el robot como estaba.</translation>
    </message>
    <message>
        <source>Start-up</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>A start-up request was refused; see the message.</source>
        <translation>Se rechazó una petición de inicio; vea el mensaje.</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Trayectoria</translation>
    </message>
    <message>
        <source>Saved %1 samples to %2 (read back)</source>
        <translation>Se guardaron %1 muestras en %2 (releídas)</translation>
    </message>
    <message>
        <source>Timeline and plots</source>
        <translation>Línea de tiempo y gráficas</translation>
    </message>
    <message>
        <source>&amp;Path</source>
        <translation>&amp;Trayectoria</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Maps</source>
        <translation>Mapas</translation>
    </message>
    <message>
        <source>Saved a video of %1 frames to %2 (read back)</source>
        <translation>Se guardó un video de %1 cuadros en %2 (releído)</translation>
    </message>
    <message>
        <source>Geometry</source>
        <translation>Geometría</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Poses</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Historial</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;abierto&gt;</translation>
    </message>
    <message>
        <source>User &amp;manual</source>
        <translation>&amp;Manual de usuario</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>A&amp;tajos de teclado</translation>
    </message>
    <message>
        <source>Robot preset or file</source>
        <translation>Robot predefinido o archivo</translation>
    </message>
    <message>
        <source>&lt;p&gt;Version %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;Versión %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <source>Save robot &amp;as…</source>
        <translation>Guardar robot &amp;como…</translation>
    </message>
    <message>
        <source>Open &amp;session…</source>
        <translation>Abr&amp;ir sesión…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>&amp;Guardar sesión</translation>
    </message>
    <message>
        <source>Save session as…</source>
        <translation>Guardar sesión como…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation>Ctrl+Shift+S</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>Ctrl+Z</source>
        <translation>Ctrl+Z</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <source>&amp;History</source>
        <translation>&amp;Historial</translation>
    </message>
    <message>
        <source>Cannot open the session “%1”:
%2</source>
        <translation>No se puede abrir la sesión «%1»:
%2</translation>
    </message>
    <message>
        <source>Opened the session %1</source>
        <translation>Se abrió la sesión %1</translation>
    </message>
    <message>
        <source>Cannot save the session:
%1</source>
        <translation>No se puede guardar la sesión:
%1</translation>
    </message>
    <message>
        <source>Saved the session to %1 (read back)</source>
        <translation>Se guardó la sesión en %1 (releída)</translation>
    </message>
    <message>
        <source>Cannot save the robot:
%1</source>
        <translation>No se puede guardar el robot:
%1</translation>
    </message>
    <message>
        <source>The robot was saved, but the model refused it.</source>
        <translation>El robot se guardó, pero el modelo lo rechazó.</translation>
    </message>
    <message>
        <source>Saved the robot to %1 (read back)</source>
        <translation>Se guardó el robot en %1 (releído)</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Abrir sesión</translation>
    </message>
    <message>
        <source>RRR Studio sessions (*.rrr);;All files (*)</source>
        <translation>Sesiones de RRR Studio (*.rrr);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Guardar sesión</translation>
    </message>
    <message>
        <source>RRR Studio sessions (*.rrr)</source>
        <translation>Sesiones de RRR Studio (*.rrr)</translation>
    </message>
    <message>
        <source>Save robot as</source>
        <translation>Guardar robot como</translation>
    </message>
    <message>
        <source>Robot files (*.json)</source>
        <translation>Archivos de robot (*.json)</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>E-stop, from any window, dialog or menu (while the machine moves, before anything else)</source>
        <translation>Paro de emergencia, desde cualquier ventana, diálogo o menú (mientras la máquina se mueve, antes que nada)</translation>
    </message>
    <message>
        <source>Q / A, W / S, E / D</source>
        <translation>Q / A, W / S, E / D</translation>
    </message>
    <message>
        <source>Jog motor M1, M2, M3 while held (Machine panel)</source>
        <translation>Mover los motores M1, M2, M3 con la tecla pulsada (panel Máquina)</translation>
    </message>
    <message>
        <source>Shift+wheel</source>
        <translation>Mayús+rueda</translation>
    </message>
    <message>
        <source>Turn the platform (robot view)</source>
        <translation>Girar la plataforma (vista del robot)</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Rueda</translation>
    </message>
    <message>
        <source>Zoom (robot view)</source>
        <translation>Zoom (vista del robot)</translation>
    </message>
    <message>
        <source>This robot has no tool point “%1”: the pose, the path and the ink are P&apos;s again.</source>
        <translation>Este robot no tiene el punto de herramienta «%1»: la pose, la trayectoria y la tinta vuelven a ser las de P.</translation>
    </message>
    <message>
        <source>Export &amp;drawing…</source>
        <translation>Exportar &amp;dibujo…</translation>
    </message>
    <message>
        <source>&amp;Ink (pen down)</source>
        <translation>&amp;Tinta (pluma abajo)</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>Export drawing</source>
        <translation>Exportar dibujo</translation>
    </message>
    <message>
        <source>There is no ink yet: play or run a path with the pen down first.</source>
        <translation>Aún no hay tinta: primero reproduzca o ejecute una trayectoria con la pluma abajo.</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg);;PNG image (*.png)</source>
        <translation>Dibujo SVG (*.svg);;Imagen PNG (*.png)</translation>
    </message>
    <message>
        <source>Resolution (dots per inch):</source>
        <translation>Resolución (puntos por pulgada):</translation>
    </message>
    <message>
        <source>Exported the drawing to %1</source>
        <translation>Dibujo exportado a %1</translation>
    </message>
    <message>
        <source> &amp;nbsp; %1 = (%2, %3) %4</source>
        <translation> &amp;nbsp; %1 = (%2, %3) %4</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>&amp;Camera: measured platform</source>
        <translation>&amp;Cámara: plataforma medida</translation>
    </message>
    <message>
        <source>Machine − camera: Δx %1, Δy %2 %3, Δφ %4°</source>
        <translation>Máquina − cámara: Δx %1, Δy %2 %3, Δφ %4°</translation>
    </message>
    <message>
        <source>Model − camera: Δx %1, Δy %2 %3, Δφ %4°</source>
        <translation>Modelo − cámara: Δx %1, Δy %2 %3, Δφ %4°</translation>
    </message>
    <message>
        <source>The measurement is not recent</source>
        <translation>La medida no es reciente</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Herramientas</translation>
    </message>
    <message>
        <source>&amp;Calibrate camera…</source>
        <translation>&amp;Calibrar cámara…</translation>
    </message>
    <message>
        <source>&amp;Print marker sheets…</source>
        <translation>&amp;Imprimir hojas de marcadores…</translation>
    </message>
    <message>
        <source>Calibrate &amp;robot…</source>
        <translation>Calibrar &amp;robot…</translation>
    </message>
    <message>
        <source>Path: %1</source>
        <translation>Trayectoria: %1</translation>
    </message>
    <message>
        <source>Ctrl+Q</source>
        <translation>Ctrl+Q</translation>
    </message>
    <message>
        <source>%1[*] — RRR Studio</source>
        <translation>%1[*] — RRR Studio</translation>
    </message>
    <message>
        <source>%1 (edited)</source>
        <translation>%1 (editado)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <source>The session has changes that are not saved.</source>
        <translation>La sesión tiene cambios que no se han guardado.</translation>
    </message>
    <message>
        <source>Save them before closing?</source>
        <translation>¿Guardarlos antes de cerrar?</translation>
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
        <source>--layers: unknown layer “%1” (known: %2).</source>
        <translation>--layers: capa desconocida «%1» (conocidas: %2).</translation>
    </message>
    <message>
        <source>  FILE.rrr        a saved session to open: its robot, pose, path, layers and view
</source>
        <translation>  ARCHIVO.rrr     una sesión guardada que abrir: su robot, pose, trayectoria, capas y vista
</translation>
    </message>
    <message>
        <source>Give one session file, not “%1” and “%2”.</source>
        <translation>Indique un solo archivo de sesión, no «%1» y «%2».</translation>
    </message>
    <message>
        <source>--path needs a path file.</source>
        <translation>--path necesita un archivo de trayectoria.</translation>
    </message>
    <message>
        <source>--video “%1”: the file must end in .mp4 or .avi.</source>
        <translation>--video «%1»: el archivo debe terminar en .mp4 o .avi.</translation>
    </message>
    <message>
        <source>--fps “%1”: expected a whole number of frames per second, 1…%2.</source>
        <translation>--fps «%1»: se esperaba un número entero de cuadros por segundo, 1…%2.</translation>
    </message>
    <message>
        <source>A session holds its robot: give either a session file or --robot, not both.</source>
        <translation>Una sesión contiene su robot: indique un archivo de sesión o --robot, no ambos.</translation>
    </message>
    <message>
        <source>Give either --screenshot or --video, not both.</source>
        <translation>Indique --screenshot o --video, no ambos.</translation>
    </message>
    <message>
        <source>--video needs --path FILE, the path to animate.</source>
        <translation>--video necesita --path ARCHIVO, la trayectoria que animar.</translation>
    </message>
    <message>
        <source>--fps applies to --video.</source>
        <translation>--fps se aplica a --video.</translation>
    </message>
    <message>
        <source>--size %1x%2: a video needs an even width and height.</source>
        <translation>--size %1x%2: un video necesita ancho y alto pares.</translation>
    </message>
    <message>
        <source>--size %1x%2: a video is at most %3 pixels on each side.</source>
        <translation>--size %1x%2: un video tiene como máximo %3 píxeles por lado.</translation>
    </message>
    <message>
        <source>--path goes with --video or --screenshot (in the window, import a path in the Path dock).</source>
        <translation>--path va con --video o --screenshot (en la ventana, importe una trayectoria en el panel Trayectoria).</translation>
    </message>
    <message>
        <source>--path with --screenshot poses the robot at the path&apos;s end: leave out --pose, --cranks and the session.</source>
        <translation>--path con --screenshot pone el robot al final de la trayectoria: omita --pose, --cranks y la sesión.</translation>
    </message>
    <message>
        <source>Usage: rrr-studio [--robot NAME|FILE] [--tool NAME] [--pose X,Y,PHI | --cranks T1,T3,T5] [--mode +++]
                  [--screenshot FILE.png|FILE.svg [--size WxH]] [--lang en|es]
                  [--path FILE --video FILE.mp4|FILE.avi [--size WxH] [--fps N]]
                  [--path FILE --screenshot FILE.png|FILE.svg]
  --robot R       preset (thesis, prototype) or robot file (.json)
  --pose X,Y,PHI  platform pose: P in robot units, PHI (θ_pot) in degrees
  --cranks T1,T3,T5  crank angles in degrees (direct solve)
  --mode M        working mode for --pose, e.g. +-+
  --screenshot F  render the robot view to F without showing a window, then exit
  --size WxH      size of the screenshot in pixels (default 1600x1000; a video&apos;s 1280x720)
  --layers L      layers drawn, e.g. grid,legend,ghosts,workspace,trace,ink,path
  --path F        path file (.gcode, .nc, .ngc, .csv, .json) for --video, or for
                  --screenshot: the robot at the path&apos;s end with what its pen drew
  --video F       render the path&apos;s animation to F (.mp4, or .avi: Motion JPEG), then exit
  --fps N         frames per second of the video, 1…240 (default 30)
  --lang L        language of the interface: en or es
</source>
        <translation>Uso: rrr-studio [--robot NOMBRE|ARCHIVO] [--tool NOMBRE] [--pose X,Y,PHI | --cranks T1,T3,T5] [--mode +++]
                  [--screenshot ARCHIVO.png|ARCHIVO.svg [--size AxA]] [--lang en|es]
                  [--path ARCHIVO --video ARCHIVO.mp4|ARCHIVO.avi [--size AxA] [--fps N]]
                  [--path ARCHIVO --screenshot ARCHIVO.png|ARCHIVO.svg]
  --robot R       robot predefinido (thesis, prototype) o archivo de robot (.json)
  --pose X,Y,PHI  pose de la plataforma: P en unidades del robot, PHI (θ_pot) en grados
  --cranks T1,T3,T5  ángulos de las manivelas en grados (problema directo)
  --mode M        modo de trabajo para --pose, p. ej. +-+
  --screenshot F  dibuja la vista del robot en F sin mostrar ventana y termina
  --size AxA      tamaño de la captura en píxeles (1600x1000 si no se indica; el de un video, 1280x720)
  --layers L      capas dibujadas, p. ej. grid,legend,ghosts,workspace,trace,ink,path (cuadrícula, leyenda, otros modos, espacio de trabajo, traza, tinta, trayectoria)
  --path F        archivo de trayectoria (.gcode, .nc, .ngc, .csv, .json) para --video, o para
                  --screenshot: el robot al final de la trayectoria con lo que dibujó su pluma
  --video F       anima la trayectoria en F (.mp4, o .avi: Motion JPEG) y termina
  --fps N         cuadros por segundo del video, 1…240 (30 si no se indica)
  --lang L        idioma de la interfaz: en o es
</translation>
    </message>
    <message>
        <source>  --tool NAME     tool point of the robot file (default P): --pose and --path are the tool&apos;s
</source>
        <translation>  --tool NOMBRE   punto de herramienta del archivo de robot (P si no se indica): --pose y --path son los de la herramienta
</translation>
    </message>
    <message>
        <source>--tool needs a tool point&apos;s name (P, or one the robot file names).</source>
        <translation>--tool necesita el nombre de un punto de herramienta (P, o uno de los que nombra el archivo de robot).</translation>
    </message>
    <message>
        <source>  --camera-image F --camera-setup S.json
                  with --screenshot: measure the platform in the picture F (markers of the
                  setup S.json) and draw it as the camera layer over the robot
</source>
        <translation>  --camera-image F --camera-setup S.json
                  con --screenshot: mide la plataforma en la imagen F (marcadores de la
                  configuración S.json) y la dibuja como capa de cámara sobre el robot
</translation>
    </message>
    <message>
        <source>  --version       print the program&apos;s version and exit
</source>
        <translation>  --version       muestra la versión del programa y termina
</translation>
    </message>
    <message>
        <source>--camera-image needs a picture file.</source>
        <translation>--camera-image necesita un archivo de imagen.</translation>
    </message>
    <message>
        <source>--camera-setup needs a camera setup file (.json).</source>
        <translation>--camera-setup necesita un archivo de configuración de cámara (.json).</translation>
    </message>
    <message>
        <source>--camera-image needs --camera-setup S.json: it says where the markers are.</source>
        <translation>--camera-image necesita --camera-setup S.json: dice dónde están los marcadores.</translation>
    </message>
    <message>
        <source>--camera-setup goes with --camera-image FILE, the picture to measure.</source>
        <translation>--camera-setup va con --camera-image ARCHIVO, la imagen que medir.</translation>
    </message>
    <message>
        <source>--camera-image goes with --screenshot (in the window, use the Camera dock).</source>
        <translation>--camera-image va con --screenshot (en la ventana, use el panel Cámara).</translation>
    </message>
    <message>
        <source>--camera-image draws the camera layer: add camera to --layers.</source>
        <translation>--camera-image dibuja la capa de cámara: añada camera a --layers.</translation>
    </message>
    <message>
        <source>--layers camera needs --camera-image FILE and --camera-setup S.json: without a picture nothing is measured.</source>
        <translation>--layers camera necesita --camera-image ARCHIVO y --camera-setup S.json: sin una imagen no se mide nada.</translation>
    </message>
</context>
</TS>
