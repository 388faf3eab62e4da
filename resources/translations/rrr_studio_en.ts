<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>QObject</name>
    <message>
        <source>Disconnected</source>
        <translation>Disconnected</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Connecting</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>Idle</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <source>Jog</source>
        <translation>Jog</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Hold</translation>
    </message>
    <message>
        <source>Alarm</source>
        <translation>Alarm</translation>
    </message>
    <message>
        <source>Door</source>
        <translation>Door</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Check</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Home</translation>
    </message>
    <message>
        <source>Sleep</source>
        <translation>Sleep</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unknown</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>cannot use the robot “%1”: %2</source>
        <translation>cannot use the robot “%1”: %2</translation>
    </message>
    <message>
        <source>cannot open the session “%1”: %2</source>
        <translation>cannot open the session “%1”: %2</translation>
    </message>
    <message>
        <source>--video “%1”: its folder does not exist.</source>
        <translation>--video “%1”: its folder does not exist.</translation>
    </message>
    <message>
        <source>--path: %1</source>
        <translation>--path: %1</translation>
    </message>
    <message>
        <source>Wrote %1: %2 frames, %3×%4 at %5 fps (%6 s of path), read back.</source>
        <translation>Wrote %1: %2 frames, %3×%4 at %5 fps (%6 s of path), read back.</translation>
    </message>
    <message>
        <source>no MP4 writer opened “%1”; wrote Motion JPEG in “%2” instead.</source>
        <translation>no MP4 writer opened “%1”; wrote Motion JPEG in “%2” instead.</translation>
    </message>
    <message>
        <source>--tool: %1</source>
        <translation>--tool: %1</translation>
    </message>
    <message>
        <source>Camera: P = (%1, %2), φ = %3°; model − camera: Δx %4, Δy %5 %6, Δφ %7°</source>
        <translation>Camera: P = (%1, %2), φ = %3°; model − camera: Δx %4, Δy %5 %6, Δφ %7°</translation>
    </message>
</context>
<context>
    <name>rrr::CameraCalibrationDialog</name>
    <message>
        <source>Camera calibration</source>
        <translation>Camera calibration</translation>
    </message>
    <message>
        <source>Print the ChArUco board (Print marker sheets…), fix it flat, and take 10 to 20 pictures with this camera at the size it measures with: the board tilted up to about 40° in different directions, covering the whole picture between them.</source>
        <translation>Print the ChArUco board (Print marker sheets…), fix it flat, and take 10 to 20 pictures with this camera at the size it measures with: the board tilted up to about 40° in different directions, covering the whole picture between them.</translation>
    </message>
    <message>
        <source>a folder of pictures of the board</source>
        <translation>a folder of pictures of the board</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>Save camera frame</source>
        <translation>Save camera frame</translation>
    </message>
    <message>
        <source>Save the Camera dock&apos;s latest frame into the folder as a PNG</source>
        <translation>Save the Camera dock&apos;s latest frame into the folder as a PNG</translation>
    </message>
    <message>
        <source>Pictures:</source>
        <translation>Pictures:</translation>
    </message>
    <message>
        <source>Board:</source>
        <translation>Board:</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Calibrate</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Picture</source>
        <translation>Picture</translation>
    </message>
    <message>
        <source>Markers</source>
        <translation>Markers</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>Corners</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Result</translation>
    </message>
    <message>
        <source>Write to setup file…</source>
        <translation>Write to setup file…</translation>
    </message>
    <message>
        <source>Set the camera section of a setup file; its markers are kept</source>
        <translation>Set the camera section of a setup file; its markers are kept</translation>
    </message>
    <message>
        <source>Reload it in the Camera dock</source>
        <translation>Reload it in the Camera dock</translation>
    </message>
    <message>
        <source>Write the camera to a setup file</source>
        <translation>Write the camera to a setup file</translation>
    </message>
    <message>
        <source>Camera setup (*.json);;All files (*)</source>
        <translation>Camera setup (*.json);;All files (*)</translation>
    </message>
    <message>
        <source>Folder of ChArUco pictures</source>
        <translation>Folder of ChArUco pictures</translation>
    </message>
    <message>
        <source>The Camera dock has no frame to save; start it first.</source>
        <translation>The Camera dock has no frame to save; start it first.</translation>
    </message>
    <message>
        <source>Cannot make the folder %1.</source>
        <translation>Cannot make the folder %1.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>Cannot write %1.</translation>
    </message>
    <message>
        <source>Saved %1 (%2×%3 px); %4 pictures in the folder.</source>
        <translation>Saved %1 (%2×%3 px); %4 pictures in the folder.</translation>
    </message>
    <message>
        <source>Reading the pictures…</source>
        <translation>Reading the pictures…</translation>
    </message>
    <message>
        <source>Reading picture %1 of %2…</source>
        <translation>Reading picture %1 of %2…</translation>
    </message>
    <message>
        <source>Finding the board: %1 of %2…</source>
        <translation>Finding the board: %1 of %2…</translation>
    </message>
    <message>
        <source>Solving for the camera…</source>
        <translation>Solving for the camera…</translation>
    </message>
    <message>
        <source>used, %1 px RMS</source>
        <translation>used, %1 px RMS</translation>
    </message>
    <message>
        <source>usable</source>
        <translation>usable</translation>
    </message>
    <message>
        <source>rejected: no board markers found</source>
        <translation>rejected: no board markers found</translation>
    </message>
    <message>
        <source>rejected: %1 corners, %2 needed</source>
        <translation>rejected: %1 corners, %2 needed</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>rejected: %1</translation>
    </message>
    <message>
        <source>Cancelled; nothing was calibrated.</source>
        <translation>Cancelled; nothing was calibrated.</translation>
    </message>
    <message>
        <source>Only %1 of %2 pictures show the board well enough (at least %3 corners); at least 3 are needed. Check the board (columns × rows, square, marker) or take more pictures.</source>
        <translation>Only %1 of %2 pictures show the board well enough (at least %3 corners); at least 3 are needed. Check the board (columns × rows, square, marker) or take more pictures.</translation>
    </message>
    <message>
        <source>The reprojection error is %1 px (more than %2 px): the pictures do not match the board described. Check columns × rows, square and marker.</source>
        <translation>The reprojection error is %1 px (more than %2 px): the pictures do not match the board described. Check columns × rows, square and marker.</translation>
    </message>
    <message>
        <source>The calibration did not converge: take pictures from more directions, with the board tilted.</source>
        <translation>The calibration did not converge: take pictures from more directions, with the board tilted.</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>Not calibrated: %1</translation>
    </message>
    <message>
        <source>Reprojection error: %1 px RMS over %2 of %3 pictures.
Camera %4×%5 px: fx %6 ± %7, fy %8 ± %9, cx %10 ± %11, cy %12 ± %13 px.
Distortion: k1 %14, k2 %15, p1 %16, p2 %17, k3 %18.</source>
        <translation>Reprojection error: %1 px RMS over %2 of %3 pictures.
Camera %4×%5 px: fx %6 ± %7, fy %8 ± %9, cx %10 ± %11, cy %12 ± %13 px.
Distortion: k1 %14, k2 %15, p1 %16, p2 %17, k3 %18.</translation>
    </message>
    <message>
        <source>Calibrated. Write it to the setup file the Camera dock measures with.</source>
        <translation>Calibrated. Write it to the setup file the Camera dock measures with.</translation>
    </message>
    <message>
        <source>Not written: %1</source>
        <translation>Not written: %1</translation>
    </message>
    <message>
        <source>Wrote the camera into %1 and read it back; its markers are kept.</source>
        <translation>Wrote the camera into %1 and read it back; its markers are kept.</translation>
    </message>
    <message>
        <source>Wrote the camera into %1 and read it back. It has no markers yet: add base_markers and platform_markers (see the README) to measure with it.</source>
        <translation>Wrote the camera into %1 and read it back. It has no markers yet: add base_markers and platform_markers (see the README) to measure with it.</translation>
    </message>
    <message>
        <source>Not reloaded: %1</source>
        <translation>Not reloaded: %1</translation>
    </message>
    <message>
        <source>The Camera dock measures with %1 now.</source>
        <translation>The Camera dock measures with %1 now.</translation>
    </message>
</context>
<context>
    <name>rrr::CameraCalibrationJob</name>
    <message>
        <source>A calibration is already running.</source>
        <translation>A calibration is already running.</translation>
    </message>
    <message>
        <source>Choose the folder of ChArUco pictures first.</source>
        <translation>Choose the folder of ChArUco pictures first.</translation>
    </message>
    <message>
        <source>cannot be read as an image</source>
        <translation>cannot be read as an image</translation>
    </message>
    <message>
        <source>is %1×%2 px, the first picture %3×%4</source>
        <translation>is %1×%2 px, the first picture %3×%4</translation>
    </message>
</context>
<context>
    <name>rrr::CameraFeed</name>
    <message>
        <source>Stop the camera before choosing another setup file.</source>
        <translation>Stop the camera before choosing another setup file.</translation>
    </message>
    <message>
        <source>Cannot use the camera setup “%1”:
%2</source>
        <translation>Cannot use the camera setup “%1”:
%2</translation>
    </message>
    <message>
        <source>The camera is already running.</source>
        <translation>The camera is already running.</translation>
    </message>
    <message>
        <source>Choose a camera setup file first: it says where the markers are.</source>
        <translation>Choose a camera setup file first: it says where the markers are.</translation>
    </message>
    <message>
        <source>%1 is still held by the stopped read, which has not returned for %2 s (is the device hung?)</source>
        <translation>%1 is still held by the stopped read, which has not returned for %2 s (is the device hung?)</translation>
    </message>
</context>
<context>
    <name>rrr::CameraImageView</name>
    <message>
        <source>No frame: choose a setup and a source, then Start.</source>
        <translation>No frame: choose a setup and a source, then Start.</translation>
    </message>
</context>
<context>
    <name>rrr::CameraPanel</name>
    <message>
        <source>camera and markers (JSON)</source>
        <translation>camera and markers (JSON)</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Choose…</translation>
    </message>
    <message>
        <source>Setup:</source>
        <translation>Setup:</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Camera</translation>
    </message>
    <message>
        <source>Video file</source>
        <translation>Video file</translation>
    </message>
    <message>
        <source>Image folder</source>
        <translation>Image folder</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Source:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>Location:</source>
        <translation>Location:</translation>
    </message>
    <message>
        <source>Loop (files and folders)</source>
        <translation>Loop (files and folders)</translation>
    </message>
    <message>
        <source>Start a video or folder again from its first frame at its end</source>
        <translation>Start a video or folder again from its first frame at its end</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <source>Set zero from camera</source>
        <translation>Set zero from camera</translation>
    </message>
    <message>
        <source>Zero set from the camera: the machine is at %1°, %2°, %3°</source>
        <translation>Zero set from the camera: the machine is at %1°, %2°, %3°</translation>
    </message>
    <message>
        <source>Set zero from camera failed: %1</source>
        <translation>Set zero from camera failed: %1</translation>
    </message>
    <message>
        <source>0, 1, … or /dev/video0</source>
        <translation>0, 1, … or /dev/video0</translation>
    </message>
    <message>
        <source>a video file</source>
        <translation>a video file</translation>
    </message>
    <message>
        <source>a folder of images</source>
        <translation>a folder of images</translation>
    </message>
    <message>
        <source>Camera setup</source>
        <translation>Camera setup</translation>
    </message>
    <message>
        <source>Camera setup (*.json);;All files (*)</source>
        <translation>Camera setup (*.json);;All files (*)</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)</source>
        <translation>Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)</translation>
    </message>
    <message>
        <source>There is no machine.</source>
        <translation>There is no machine.</translation>
    </message>
    <message>
        <source>Setting zero from the camera…</source>
        <translation>Setting zero from the camera…</translation>
    </message>
    <message>
        <source>Set zero from camera refused: %1</source>
        <translation>Set zero from camera refused: %1</translation>
    </message>
    <message>
        <source>Measured pose: —</source>
        <translation>Measured pose: —</translation>
    </message>
    <message>
        <source>Measured pose: x = %1, y = %2, φ = %3</source>
        <translation>Measured pose: x = %1, y = %2, φ = %3</translation>
    </message>
    <message>
        <source>Error estimate: corners RMS %1 (%2 px), largest %3; σ x %4, y %5, φ %6°</source>
        <translation>Error estimate: corners RMS %1 (%2 px), largest %3; σ x %4, y %5, φ %6°</translation>
    </message>
    <message>
        <source>Measured pose: — (not measured in this frame)</source>
        <translation>Measured pose: — (not measured in this frame)</translation>
    </message>
    <message>
        <source>Frame %1: %2 frames/s measured, %3 skipped by the display</source>
        <translation>Frame %1: %2 frames/s measured, %3 skipped by the display</translation>
    </message>
    <message>
        <source>Choose a camera setup file first</source>
        <translation>Choose a camera setup file first</translation>
    </message>
    <message>
        <source>Not started.</source>
        <translation>Not started.</translation>
    </message>
    <message>
        <source>Choose a setup file, then a source.</source>
        <translation>Choose a setup file, then a source.</translation>
    </message>
    <message>
        <source>Opening the source…</source>
        <translation>Opening the source…</translation>
    </message>
    <message>
        <source>Running: %1.</source>
        <translation>Running: %1.</translation>
    </message>
    <message>
        <source>Paused: %1.</source>
        <translation>Paused: %1.</translation>
    </message>
    <message>
        <source>Stopped.</source>
        <translation>Stopped.</translation>
    </message>
    <message>
        <source>Ended: %1.</source>
        <translation>Ended: %1.</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Failed: %1</translation>
    </message>
    <message>
        <source>All markers seen.</source>
        <translation>All markers seen.</translation>
    </message>
    <message>
        <source>base %1</source>
        <translation>base %1</translation>
    </message>
    <message>
        <source>platform %1</source>
        <translation>platform %1</translation>
    </message>
    <message>
        <source>Markers not seen: %1.</source>
        <translation>Markers not seen: %1.</translation>
    </message>
    <message>
        <source>Not now: %1</source>
        <translation>Not now: %1</translation>
    </message>
    <message>
        <source>Solve the averaged pose in the model&apos;s working mode (%1) and declare those cranks the machine&apos;s present position</source>
        <translation>Solve the averaged pose in the model&apos;s working mode (%1) and declare those cranks the machine&apos;s present position</translation>
    </message>
    <message>
        <source>Calibrate camera…</source>
        <translation>Calibrate camera…</translation>
    </message>
    <message>
        <source>Print marker sheets…</source>
        <translation>Print marker sheets…</translation>
    </message>
    <message>
        <source>Calibrate robot…</source>
        <translation>Calibrate robot…</translation>
    </message>
    <message>
        <source>Identify the robot&apos;s real geometry from camera samples (Tools → Calibrate robot…)</source>
        <translation>Identify the robot&apos;s real geometry from camera samples (Tools → Calibrate robot…)</translation>
    </message>
    <message>
        <source>Waiting for the stopped read of this source to return (at most %1 s)…</source>
        <translation>Waiting for the stopped read of this source to return (at most %1 s)…</translation>
    </message>
    <message>
        <source> frames</source>
        <translation> frames</translation>
    </message>
    <message>
        <source>While the machine stands still, the pose is averaged over this many of the latest frames; Set zero from camera and calibration samples use the average</source>
        <translation>While the machine stands still, the pose is averaged over this many of the latest frames; Set zero from camera and calibration samples use the average</translation>
    </message>
    <message>
        <source>Average:</source>
        <translation>Average:</translation>
    </message>
    <message>
        <source>Averaged pose: — (no measured frame since the machine last moved)</source>
        <translation>Averaged pose: — (no measured frame since the machine last moved)</translation>
    </message>
    <message>
        <source>Averaged over %1 of %2 frames while the machine stands still: x = %3, y = %4, φ = %5; σ x %6, y %7, φ %8°</source>
        <translation>Averaged over %1 of %2 frames while the machine stands still: x = %3, y = %4, φ = %5; σ x %6, y %7, φ %8°</translation>
    </message>
</context>
<context>
    <name>rrr::CameraSnapshot</name>
    <message>
        <source>Cannot use the camera setup “%1”: %2</source>
        <translation>Cannot use the camera setup “%1”: %2</translation>
    </message>
    <message>
        <source>The camera image “%1” is not a file.</source>
        <translation>The camera image “%1” is not a file.</translation>
    </message>
    <message>
        <source>The camera image “%1” cannot be read as an image.</source>
        <translation>The camera image “%1” cannot be read as an image.</translation>
    </message>
    <message>
        <source>The camera image “%1”: %2</source>
        <translation>The camera image “%1”: %2</translation>
    </message>
</context>
<context>
    <name>rrr::CameraWorker</name>
    <message>
        <source>the camera stopped: %1</source>
        <translation>the camera stopped: %1</translation>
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
        <translation>the measured pose %1 is out of reach in working mode %2</translation>
    </message>
    <message>
        <source>: B%1 lies %2 beyond the reach of chain %1</source>
        <translation>: B%1 lies %2 beyond the reach of chain %1</translation>
    </message>
    <message>
        <source>: B%1 lies %2 too close to A%1 for chain %1</source>
        <translation>: B%1 lies %2 too close to A%1 for chain %1</translation>
    </message>
    <message>
        <source>the measured pose %1 cannot be solved</source>
        <translation>the measured pose %1 cannot be solved</translation>
    </message>
    <message>
        <source>connect a machine first</source>
        <translation>connect a machine first</translation>
    </message>
    <message>
        <source>the latest frame has no measurement (see the camera&apos;s status)</source>
        <translation>the latest frame has no measurement (see the camera&apos;s status)</translation>
    </message>
    <message>
        <source>there is no camera measurement: start the camera</source>
        <translation>there is no camera measurement: start the camera</translation>
    </message>
    <message>
        <source>the measurement is older than %1 s</source>
        <translation>the measurement is older than %1 s</translation>
    </message>
</context>
<context>
    <name>rrr::CharucoBoardFields</name>
    <message>
        <source>Squares across</source>
        <translation>Squares across</translation>
    </message>
    <message>
        <source>Squares down</source>
        <translation>Squares down</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Side of a square, as printed (measure it)</source>
        <translation>Side of a square, as printed (measure it)</translation>
    </message>
    <message>
        <source>Side of a marker&apos;s black square, as printed</source>
        <translation>Side of a marker&apos;s black square, as printed</translation>
    </message>
    <message>
        <source>squares of</source>
        <translation>squares of</translation>
    </message>
    <message>
        <source>marker</source>
        <translation>marker</translation>
    </message>
</context>
<context>
    <name>rrr::DirectPanel</name>
    <message>
        <source>Crank angles</source>
        <translation>Crank angles</translation>
    </message>
    <message>
        <source>Crank E%1 of chain %2, turned by motor M%2</source>
        <translation>Crank E%1 of chain %2, turned by motor M%2</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Apply</translation>
    </message>
    <message>
        <source>Home cranks</source>
        <translation>Home cranks</translation>
    </message>
    <message>
        <source>The thesis&apos;s start cranks: 9°, 115°, 235°</source>
        <translation>The thesis&apos;s start cranks: 9°, 115°, 235°</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Solve as soon as a value changes</source>
        <translation>Solve as soon as a value changes</translation>
    </message>
    <message>
        <source>Platform and passive links</source>
        <translation>Platform and passive links</translation>
    </message>
    <message>
        <source>θ%1: passive link E%1 of chain %2</source>
        <translation>θ%1: passive link E%1 of chain %2</translation>
    </message>
    <message>
        <source>Assembly modes</source>
        <translation>Assembly modes</translation>
    </message>
    <message>
        <source>Every platform pose that closes with these cranks; pick one to draw it</source>
        <translation>Every platform pose that closes with these cranks; pick one to draw it</translation>
    </message>
    <message>
        <source>near a singularity</source>
        <translation>near a singularity</translation>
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
        <translation>Greyed below: the previous solution, kept.</translation>
    </message>
</context>
<context>
    <name>rrr::DocumentHistory</name>
    <message>
        <source>Edit geometry</source>
        <translation>Edit geometry</translation>
    </message>
    <message>
        <source>Move platform</source>
        <translation>Move platform</translation>
    </message>
    <message>
        <source>Change working mode</source>
        <translation>Change working mode</translation>
    </message>
    <message>
        <source>Turn cranks</source>
        <translation>Turn cranks</translation>
    </message>
    <message>
        <source>Choose assembly mode</source>
        <translation>Choose assembly mode</translation>
    </message>
    <message>
        <source>Edit path</source>
        <translation>Edit path</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Change</translation>
    </message>
    <message>
        <source>Choose tool point</source>
        <translation>Choose tool point</translation>
    </message>
    <message>
        <source>Edit named poses</source>
        <translation>Edit named poses</translation>
    </message>
    <message>
        <source>Place drawing</source>
        <translation>Place drawing</translation>
    </message>
</context>
<context>
    <name>rrr::EmergencyStop</name>
    <message>
        <source>E-STOP latched</source>
        <translation>E-STOP latched</translation>
    </message>
    <message>
        <source>E-STOP (Esc)</source>
        <translation>E-STOP (Esc)</translation>
    </message>
    <message>
        <source>The E-stop is latched: every motion is refused until Clear E-stop (Machine panel)</source>
        <translation>The E-stop is latched: every motion is refused until Clear E-stop (Machine panel)</translation>
    </message>
    <message>
        <source>Emergency stop (Esc, from anywhere): stop the machine and latch until cleared</source>
        <translation>Emergency stop (Esc, from anywhere): stop the machine and latch until cleared</translation>
    </message>
</context>
<context>
    <name>rrr::ExportDialog</name>
    <message>
        <source>Export image</source>
        <translation>Export image</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Width</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Height</translation>
    </message>
    <message>
        <source>%1× (PNG only)</source>
        <translation>%1× (PNG only)</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Scale</translation>
    </message>
    <message>
        <source>Caption with robot, pose and angles</source>
        <translation>Caption with robot, pose and angles</translation>
    </message>
    <message>
        <source>Leave empty for the default caption</source>
        <translation>Leave empty for the default caption</translation>
    </message>
    <message>
        <source>Caption text</source>
        <translation>Caption text</translation>
    </message>
</context>
<context>
    <name>rrr::FeedPoseCamera</name>
    <message>
        <source>the camera was closed</source>
        <translation>the camera was closed</translation>
    </message>
    <message>
        <source>the camera is not running: start it in the Camera dock</source>
        <translation>the camera is not running: start it in the Camera dock</translation>
    </message>
    <message>
        <source>the camera is stopped: start it in the Camera dock</source>
        <translation>the camera is stopped: start it in the Camera dock</translation>
    </message>
    <message>
        <source>the camera source has ended (%1)</source>
        <translation>the camera source has ended (%1)</translation>
    </message>
    <message>
        <source>the camera failed: %1</source>
        <translation>the camera failed: %1</translation>
    </message>
    <message>
        <source>no frame from the camera in %1 s</source>
        <translation>no frame from the camera in %1 s</translation>
    </message>
    <message>
        <source> (it is paused)</source>
        <translation> (it is paused)</translation>
    </message>
    <message>
        <source>only %1 of the %2 frames to average came from the camera in %3 s</source>
        <translation>only %1 of the %2 frames to average came from the camera in %3 s</translation>
    </message>
</context>
<context>
    <name>rrr::GeometryPanel</name>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Units</translation>
    </message>
    <message>
        <source>Chains</source>
        <translation>Chains</translation>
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
        <translation>Crank</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Link</translation>
    </message>
    <message>
        <source>Chain %1</source>
        <translation>Chain %1</translation>
    </message>
    <message>
        <source>Platform joints (platform frame, from P)</source>
        <translation>Platform joints (platform frame, from P)</translation>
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
        <translation>Equilateral</translation>
    </message>
    <message>
        <source>Replace the platform with an equilateral triangle of this side</source>
        <translation>Replace the platform with an equilateral triangle of this side</translation>
    </message>
    <message>
        <source>P at the centroid</source>
        <translation>P at the centroid</translation>
    </message>
    <message>
        <source>P at b1</source>
        <translation>P at b1</translation>
    </message>
    <message>
        <source>side</source>
        <translation>side</translation>
    </message>
    <message>
        <source>Drag base joints in the view</source>
        <translation>Drag base joints in the view</translation>
    </message>
    <message>
        <source>Use it at its home pose</source>
        <translation>Use it at its home pose</translation>
    </message>
    <message>
        <source>The robot cannot be assembled.</source>
        <translation>The robot cannot be assembled.</translation>
    </message>
    <message>
        <source>Chain %1 crank</source>
        <translation>Chain %1 crank</translation>
    </message>
    <message>
        <source>Chain %1 link</source>
        <translation>Chain %1 link</translation>
    </message>
    <message>
        <source>A%1</source>
        <translation>A%1</translation>
    </message>
    <message>
        <source>Ground joints</source>
        <translation>Ground joints</translation>
    </message>
    <message>
        <source>Platform joints</source>
        <translation>Platform joints</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1: %2 is out of range; the field takes %3 to %4.</source>
        <translation>%1: %2 is out of range; the field takes %3 to %4.</translation>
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
        <translation>%1 · P = (%2, %3) %4 · θ_pot = %5 · mode %6 · %7</translation>
    </message>
    <message>
        <source>The image size %1×%2 is outside %3…%4 pixels.</source>
        <translation>The image size %1×%2 is outside %3…%4 pixels.</translation>
    </message>
    <message>
        <source>The scale %1 is outside 0.25…8.</source>
        <translation>The scale %1 is outside 0.25…8.</translation>
    </message>
    <message>
        <source>Cannot write “%1”.</source>
        <translation>Cannot write “%1”.</translation>
    </message>
    <message>
        <source>The image would be too large (%1 pixels).</source>
        <translation>The image would be too large (%1 pixels).</translation>
    </message>
    <message>
        <source>“%1” is neither a .png nor a .svg file.</source>
        <translation>“%1” is neither a .png nor a .svg file.</translation>
    </message>
</context>
<context>
    <name>rrr::InkExport</name>
    <message>
        <source>There is no ink to export: nothing was drawn with the pen down.</source>
        <translation>There is no ink to export: nothing was drawn with the pen down.</translation>
    </message>
    <message>
        <source>Cannot write “%1”: %2</source>
        <translation>Cannot write “%1”: %2</translation>
    </message>
    <message>
        <source>“%1” does not read back as written.</source>
        <translation>“%1” does not read back as written.</translation>
    </message>
    <message>
        <source>The resolution %1 dpi is out of range (%2 to %3).</source>
        <translation>The resolution %1 dpi is out of range (%2 to %3).</translation>
    </message>
    <message>
        <source>The drawing is too large for an image at %1 dpi.</source>
        <translation>The drawing is too large for an image at %1 dpi.</translation>
    </message>
    <message>
        <source>Cannot write “%1”.</source>
        <translation>Cannot write “%1”.</translation>
    </message>
    <message>
        <source>“%1” does not read back as the drawing: %2</source>
        <translation>“%1” does not read back as the drawing: %2</translation>
    </message>
</context>
<context>
    <name>rrr::InversePanel</name>
    <message>
        <source>Platform pose</source>
        <translation>Platform pose</translation>
    </message>
    <message>
        <source>Platform angle: direction from platform point 3 to P, from +x, counter-clockwise</source>
        <translation>Platform angle: direction from platform point 3 to P, from +x, counter-clockwise</translation>
    </message>
    <message>
        <source>Elbow sign of chains 1, 2, 3: + when crank × link points out of the screen</source>
        <translation>Elbow sign of chains 1, 2, 3: + when crank × link points out of the screen</translation>
    </message>
    <message>
        <source>Working mode</source>
        <translation>Working mode</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Apply</translation>
    </message>
    <message>
        <source>Home pose</source>
        <translation>Home pose</translation>
    </message>
    <message>
        <source>The thesis&apos;s start pose: X = 0, Y = 1000, θ = 150° (scaled to the robot)</source>
        <translation>The thesis&apos;s start pose: X = 0, Y = 1000, θ = 150° (scaled to the robot)</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Solve as soon as a value changes</source>
        <translation>Solve as soon as a value changes</translation>
    </message>
    <message>
        <source>Joint angles</source>
        <translation>Joint angles</translation>
    </message>
    <message>
        <source>θ%1: crank E%1, driven by motor M%2</source>
        <translation>θ%1: crank E%1, driven by motor M%2</translation>
    </message>
    <message>
        <source>θ%1: passive link E%1</source>
        <translation>θ%1: passive link E%1</translation>
    </message>
    <message>
        <source>θ%1  crank, chain %2</source>
        <translation>θ%1  crank, chain %2</translation>
    </message>
    <message>
        <source>θ%1  passive link, chain %2</source>
        <translation>θ%1  passive link, chain %2</translation>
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
        <translation>The platform point the pose is given for: P, or a tool point of the robot file (e.g. the pen); paths and the ink follow it too</translation>
    </message>
    <message>
        <source>Tool point</source>
        <translation>Tool point</translation>
    </message>
    <message>
        <source>P (reference point)</source>
        <translation>P (reference point)</translation>
    </message>
    <message>
        <source>the operation point P</source>
        <translation>the operation point P</translation>
    </message>
    <message>
        <source>the tool point %1</source>
        <translation>the tool point %1</translation>
    </message>
    <message>
        <source>X of %1</source>
        <translation>X of %1</translation>
    </message>
    <message>
        <source>Y of %1</source>
        <translation>Y of %1</translation>
    </message>
</context>
<context>
    <name>rrr::MachineConsole</name>
    <message>
        <source>Connections</source>
        <translation>Connections</translation>
    </message>
    <message>
        <source>Lines sent</source>
        <translation>Lines sent</translation>
    </message>
    <message>
        <source>Lines received</source>
        <translation>Lines received</translation>
    </message>
    <message>
        <source>State changes</source>
        <translation>State changes</translation>
    </message>
    <message>
        <source>Refusals</source>
        <translation>Refusals</translation>
    </message>
    <message>
        <source>E-stops</source>
        <translation>E-stops</translation>
    </message>
    <message>
        <source>Clears</source>
        <translation>Clears</translation>
    </message>
    <message>
        <source>Aborts</source>
        <translation>Aborts</translation>
    </message>
    <message>
        <source>Outcomes</source>
        <translation>Outcomes</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Messages</translation>
    </message>
    <message>
        <source>Errors</source>
        <translation>Errors</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Show</translation>
    </message>
    <message>
        <source>Which kinds of event the console shows</source>
        <translation>Which kinds of event the console shows</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>Copy</translation>
    </message>
    <message>
        <source>Copy the lines shown, with their dates, to the clipboard</source>
        <translation>Copy the lines shown, with their dates, to the clipboard</translation>
    </message>
    <message>
        <source>Not written to a file.</source>
        <translation>Not written to a file.</translation>
    </message>
    <message>
        <source>The log file cannot be written: %1. The machine goes on; the console still shows every event.</source>
        <translation>The log file cannot be written: %1. The machine goes on; the console still shows every event.</translation>
    </message>
    <message>
        <source>Also written to %1</source>
        <translation>Also written to %1</translation>
    </message>
</context>
<context>
    <name>rrr::MachineMotorDialog</name>
    <message>
        <source>Motor settings</source>
        <translation>Motor settings</translation>
    </message>
    <message>
        <source>Steps/rev</source>
        <translation>Steps/rev</translation>
    </message>
    <message>
        <source>Microsteps</source>
        <translation>Microsteps</translation>
    </message>
    <message>
        <source>Gear ratio</source>
        <translation>Gear ratio</translation>
    </message>
    <message>
        <source>Invert direction</source>
        <translation>Invert direction</translation>
    </message>
    <message>
        <source>Soft limits</source>
        <translation>Soft limits</translation>
    </message>
    <message>
        <source>Min crank angle</source>
        <translation>Min crank angle</translation>
    </message>
    <message>
        <source>Max crank angle</source>
        <translation>Max crank angle</translation>
    </message>
    <message>
        <source>Max speed</source>
        <translation>Max speed</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Acceleration</translation>
    </message>
    <message>
        <source>M%1</source>
        <translation>M%1</translation>
    </message>
    <message>
        <source>Motor turns per crank turn (122/28 on the prototype)</source>
        <translation>Motor turns per crank turn (122/28 on the prototype)</translation>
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
        <translation>Cannot read the controller&apos;s settings: %1</translation>
    </message>
    <message>
        <source>steps per crank degree</source>
        <translation>steps per crank degree</translation>
    </message>
    <message>
        <source>maximum rate [°/min]</source>
        <translation>maximum rate [°/min]</translation>
    </message>
    <message>
        <source>acceleration [°/s²]</source>
        <translation>acceleration [°/s²]</translation>
    </message>
    <message>
        <source>travel [°]</source>
        <translation>travel [°]</translation>
    </message>
    <message>
        <source>(not reported)</source>
        <translation>(not reported)</translation>
    </message>
    <message>
        <source>$%1  M%2 %3:  %4 → %5%6</source>
        <translation>$%1  M%2 %3:  %4 → %5%6</translation>
    </message>
    <message>
        <source>   (changes)</source>
        <translation>   (changes)</translation>
    </message>
    <message>
        <source>Configure the controller</source>
        <translation>Configure the controller</translation>
    </message>
    <message>
        <source>Configure writes the motor settings into the controller&apos;s stored settings:</source>
        <translation>Configure writes the motor settings into the controller&apos;s stored settings:</translation>
    </message>
    <message>
        <source>Write them</source>
        <translation>Write them</translation>
    </message>
    <message>
        <source>Run the controller&apos;s homing cycle ($H) to its limit switches; a machine without switches cannot home</source>
        <translation>Run the controller&apos;s homing cycle ($H) to its limit switches; a machine without switches cannot home</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation>Simulated</translation>
    </message>
    <message>
        <source>GRBL (serial)</source>
        <translation>GRBL (serial)</translation>
    </message>
    <message>
        <source>Parallel port</source>
        <translation>Parallel port</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>Drive</translation>
    </message>
    <message>
        <source>No hardware: the motors are simulated.</source>
        <translation>No hardware: the motors are simulated.</translation>
    </message>
    <message>
        <source>Serial port, or any device path</source>
        <translation>Serial port, or any device path</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Refresh</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Device</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <source>M%1 (θ%2)</source>
        <translation>M%1 (θ%2)</translation>
    </message>
    <message>
        <source>Joint jog</source>
        <translation>Joint jog</translation>
    </message>
    <message>
        <source>Continuous (hold)</source>
        <translation>Continuous (hold)</translation>
    </message>
    <message>
        <source>1 step</source>
        <translation>1 step</translation>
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
        <translation>Step</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Speed</translation>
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
        <translation>Hold for a continuous jog; keys %1</translation>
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
        <translation>Machine</translation>
    </message>
    <message>
        <source>Go to model pose</source>
        <translation>Go to model pose</translation>
    </message>
    <message>
        <source>Follow the model</source>
        <translation>Follow the model</translation>
    </message>
    <message>
        <source>Declare the machine to be at the cranks shown by the model now</source>
        <translation>Declare the machine to be at the cranks shown by the model now</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Hold</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Reset</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>Unlock</translation>
    </message>
    <message>
        <source>Homing cycle</source>
        <translation>Homing cycle</translation>
    </message>
    <message>
        <source>Motor settings…</source>
        <translation>Motor settings…</translation>
    </message>
    <message>
        <source>E-STOP (Esc)</source>
        <translation>E-STOP (Esc)</translation>
    </message>
    <message>
        <source>Controller configured from the motor settings</source>
        <translation>Controller configured from the motor settings</translation>
    </message>
    <message>
        <source>Configuration failed: %1</source>
        <translation>Configuration failed: %1</translation>
    </message>
    <message>
        <source>Choose a serial port or type its path</source>
        <translation>Choose a serial port or type its path</translation>
    </message>
    <message>
        <source>Type the parallel port device, e.g. /dev/parport0</source>
        <translation>Type the parallel port device, e.g. /dev/parport0</translation>
    </message>
    <message>
        <source>Follow stopped: %1</source>
        <translation>Follow stopped: %1</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <source>%1°  (%2 steps)</source>
        <translation>%1°  (%2 steps)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Move ended: %1</source>
        <translation>Move ended: %1</translation>
    </message>
    <message>
        <source>Motor settings refused: %1</source>
        <translation>Motor settings refused: %1</translation>
    </message>
    <message>
        <source>Motor settings saved</source>
        <translation>Motor settings saved</translation>
    </message>
    <message>
        <source>Pins…</source>
        <translation>Pins…</translation>
    </message>
    <message>
        <source>Pins refused: %1</source>
        <translation>Pins refused: %1</translation>
    </message>
    <message>
        <source>Clear E-stop</source>
        <translation>Clear E-stop</translation>
    </message>
    <message>
        <source>Allow motion again once the machine is safe</source>
        <translation>Allow motion again once the machine is safe</translation>
    </message>
    <message>
        <source>Declare the machine to be at the thesis home cranks (9°, 115°, 235°)</source>
        <translation>Declare the machine to be at the thesis home cranks (9°, 115°, 235°)</translation>
    </message>
    <message>
        <source>Configure</source>
        <translation>Configure</translation>
    </message>
    <message>
        <source>Configure the controller: write $100..$132 from the motor settings</source>
        <translation>Configure the controller: write $100..$132 from the motor settings</translation>
    </message>
    <message>
        <source>Emergency stop: motion stopped. Press Clear E-stop when the machine is safe.</source>
        <translation>Emergency stop: motion stopped. Press Clear E-stop when the machine is safe.</translation>
    </message>
    <message>
        <source>%1 — E-STOP (drive: %2)</source>
        <translation>%1 — E-STOP (drive: %2)</translation>
    </message>
    <message>
        <source>Set zero: model</source>
        <translation>Set zero: model</translation>
    </message>
    <message>
        <source>Set zero: home cranks</source>
        <translation>Set zero: home cranks</translation>
    </message>
    <message>
        <source>Set zero failed: %1</source>
        <translation>Set zero failed: %1</translation>
    </message>
    <message>
        <source>Zero set: the machine is at %1°, %2°, %3°</source>
        <translation>Zero set: the machine is at %1°, %2°, %3°</translation>
    </message>
    <message>
        <source>The controller did not confirm the E-stop (%1): switch the motor power off</source>
        <translation>The controller did not confirm the E-stop (%1): switch the motor power off</translation>
    </message>
    <message>
        <source>Not zeroed: the position is unknown. Set zero or home before absolute moves.</source>
        <translation>Not zeroed: the position is unknown. Set zero or home before absolute moves.</translation>
    </message>
    <message>
        <source>the E-stop is latched: press Clear E-stop when the machine is safe</source>
        <translation>the E-stop is latched: press Clear E-stop when the machine is safe</translation>
    </message>
    <message>
        <source>%1 refused: %2</source>
        <translation>%1 refused: %2</translation>
    </message>
    <message>
        <source>Jog</source>
        <translation>Jog</translation>
    </message>
    <message>
        <source>Platform jog</source>
        <translation>Platform jog</translation>
    </message>
    <message>
        <source>Set zero</source>
        <translation>Set zero</translation>
    </message>
    <message>
        <source>Motion stopped: %1</source>
        <translation>Motion stopped: %1</translation>
    </message>
    <message>
        <source>Keep DTR</source>
        <translation>Keep DTR</translation>
    </message>
    <message>
        <source>Keep DTR up when the port closes, so that an Arduino does not reboot (and lose its position) on every reconnect; the first connection after plugging in still reboots it</source>
        <translation>Keep DTR up when the port closes, so that an Arduino does not reboot (and lose its position) on every reconnect; the first connection after plugging in still reboots it</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>After each pen down (M3) or up (M5) the motion waits this long for the pen&apos;s electromagnet to settle (0 to 5 s; the next connection uses it)</source>
        <translation>After each pen down (M3) or up (M5) the motion waits this long for the pen&apos;s electromagnet to settle (0 to 5 s; the next connection uses it)</translation>
    </message>
    <message>
        <source>Pen settle</source>
        <translation>Pen settle</translation>
    </message>
    <message>
        <source>Start afresh</source>
        <translation>Start afresh</translation>
    </message>
    <message>
        <source>The simulated machine keeps its position, zero and E-stop latch between sessions, like a powered controller; this starts it afresh at the home cranks, zeroed</source>
        <translation>The simulated machine keeps its position, zero and E-stop latch between sessions, like a powered controller; this starts it afresh at the home cranks, zeroed</translation>
    </message>
    <message>
        <source>Controls</source>
        <translation>Controls</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>Console</translation>
    </message>
    <message>
        <source>Moves the platform in the current working mode</source>
        <translation>Moves the platform in the current working mode</translation>
    </message>
</context>
<context>
    <name>rrr::MachineParportDialog</name>
    <message>
        <source>Parallel port pins</source>
        <translation>Parallel port pins</translation>
    </message>
    <message>
        <source>Step / direction (L297-style controller)</source>
        <translation>Step / direction (L297-style controller)</translation>
    </message>
    <message>
        <source>Direct phases, full step</source>
        <translation>Direct phases, full step</translation>
    </message>
    <message>
        <source>Direct phases, half step</source>
        <translation>Direct phases, half step</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Step</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Direction</translation>
    </message>
    <message>
        <source>Phases A1 A2 B1 B2</source>
        <translation>Phases A1 A2 B1 B2</translation>
    </message>
    <message>
        <source>M%1</source>
        <translation>M%1</translation>
    </message>
    <message>
        <source>Four pins: coil A ends, coil B ends, e.g. D0 D1 D2 D3</source>
        <translation>Four pins: coil A ends, coil B ends, e.g. D0 D1 D2 D3</translation>
    </message>
    <message>
        <source>Pins: D0–D7 (pins 2–9), C0–C3 (pins 1, 14, 16, 17); &apos;!&apos; inverts.</source>
        <translation>Pins: D0–D7 (pins 2–9), C0–C3 (pins 1, 14, 16, 17); &apos;!&apos; inverts.</translation>
    </message>
    <message>
        <source>Step length</source>
        <translation>Step length</translation>
    </message>
    <message>
        <source>Step space</source>
        <translation>Step space</translation>
    </message>
    <message>
        <source>Direction setup</source>
        <translation>Direction setup</translation>
    </message>
    <message>
        <source>Direction hold</source>
        <translation>Direction hold</translation>
    </message>
    <message>
        <source> ns</source>
        <translation> ns</translation>
    </message>
    <message>
        <source>Real-time priority (SCHED_FIFO) when permitted</source>
        <translation>Real-time priority (SCHED_FIFO) when permitted</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a pin (D0–D7 or C0–C3, &apos;!&apos; to invert)</source>
        <translation>%1: &apos;%2&apos; is not a pin (D0–D7 or C0–C3, &apos;!&apos; to invert)</translation>
    </message>
    <message>
        <source>M%1 step</source>
        <translation>M%1 step</translation>
    </message>
    <message>
        <source>M%1 direction</source>
        <translation>M%1 direction</translation>
    </message>
    <message>
        <source>M%1 phases: four pins expected, got %2</source>
        <translation>M%1 phases: four pins expected, got %2</translation>
    </message>
    <message>
        <source>M%1 phases: &apos;%2&apos; is not a pin</source>
        <translation>M%1 phases: &apos;%2&apos; is not a pin</translation>
    </message>
    <message>
        <source>Pen</source>
        <translation>Pen</translation>
    </message>
    <message>
        <source>None (runs work no pen)</source>
        <translation>None (runs work no pen)</translation>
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
        <translation>The output wired to the pen&apos;s electromagnet driver: a data or a control pin</translation>
    </message>
    <message>
        <source>Inverted (low = pen down)</source>
        <translation>Inverted (low = pen down)</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>How long the machine stands still after the pen moved, before motion resumes</source>
        <translation>How long the machine stands still after the pen moved, before motion resumes</translation>
    </message>
    <message>
        <source>Pen pin</source>
        <translation>Pen pin</translation>
    </message>
    <message>
        <source>Settle delay</source>
        <translation>Settle delay</translation>
    </message>
</context>
<context>
    <name>rrr::ManualWindow</name>
    <message>
        <source>RRR Studio — User manual</source>
        <translation>RRR Studio — User manual</translation>
    </message>
</context>
<context>
    <name>rrr::MapLayer</name>
    <message>
        <source>Closeness to the nearer singularity</source>
        <translation>Closeness to the nearer singularity</translation>
    </message>
    <message>
        <source>Dexterity (inverse condition number)</source>
        <translation>Dexterity (inverse condition number)</translation>
    </message>
    <message>
        <source>Reachable platform angles (°)</source>
        <translation>Reachable platform angles (°)</translation>
    </message>
    <message>
        <source>Working modes away from singularities</source>
        <translation>Working modes away from singularities</translation>
    </message>
    <message>
        <source>at φ = %1°</source>
        <translation>at φ = %1°</translation>
    </message>
    <message>
        <source>, mode %1</source>
        <translation>, mode %1</translation>
    </message>
    <message>
        <source>type II singularity</source>
        <translation>type II singularity</translation>
    </message>
    <message>
        <source>scale: this map&apos;s range</source>
        <translation>scale: this map&apos;s range</translation>
    </message>
</context>
<context>
    <name>rrr::MapPanel</name>
    <message>
        <source>Singularity closeness</source>
        <translation>Singularity closeness</translation>
    </message>
    <message>
        <source>Dexterity</source>
        <translation>Dexterity</translation>
    </message>
    <message>
        <source>Working modes</source>
        <translation>Working modes</translation>
    </message>
    <message>
        <source>Orientation workspace</source>
        <translation>Orientation workspace</translation>
    </message>
    <message>
        <source>At the platform angle and working mode shown; the orientation workspace covers every angle</source>
        <translation>At the platform angle and working mode shown; the orientation workspace covers every angle</translation>
    </message>
    <message>
        <source>Cells along the longer side of the workspace</source>
        <translation>Cells along the longer side of the workspace</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>Map</translation>
    </message>
    <message>
        <source>Resolution</source>
        <translation>Resolution</translation>
    </message>
    <message>
        <source>Compute</source>
        <translation>Compute</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Show in the view</source>
        <translation>Show in the view</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>Export PNG…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Export CSV…</translation>
    </message>
    <message>
        <source>The robot changed: compute the map again.</source>
        <translation>The robot changed: compute the map again.</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Computing…</translation>
    </message>
    <message>
        <source>%1 × %2 cells; reachable area %3</source>
        <translation>%1 × %2 cells; reachable area %3</translation>
    </message>
    <message>
        <source>; dexterous (every φ) area %1</source>
        <translation>; dexterous (every φ) area %1</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelled.</translation>
    </message>
    <message>
        <source>No map: %1</source>
        <translation>No map: %1</translation>
    </message>
    <message>
        <source>There is no map to export.</source>
        <translation>There is no map to export.</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>Cannot write %1.</translation>
    </message>
    <message>
        <source>%1 does not read back as written.</source>
        <translation>%1 does not read back as written.</translation>
    </message>
    <message>
        <source>Export map image</source>
        <translation>Export map image</translation>
    </message>
    <message>
        <source>Export map values</source>
        <translation>Export map values</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG image (*.png)</translation>
    </message>
    <message>
        <source>CSV file (*.csv)</source>
        <translation>CSV file (*.csv)</translation>
    </message>
    <message>
        <source>Export map</source>
        <translation>Export map</translation>
    </message>
    <message>
        <source>Saved %1 (read back).</source>
        <translation>Saved %1 (read back).</translation>
    </message>
    <message>
        <source>Cancelled; the map shown is the one computed before.</source>
        <translation>Cancelled; the map shown is the one computed before.</translation>
    </message>
</context>
<context>
    <name>rrr::MarkerSheetDialog</name>
    <message>
        <source>Print marker sheets</source>
        <translation>Print marker sheets</translation>
    </message>
    <message>
        <source>The setup&apos;s markers</source>
        <translation>The setup&apos;s markers</translation>
    </message>
    <message>
        <source>A ChArUco board (camera calibration)</source>
        <translation>A ChArUco board (camera calibration)</translation>
    </message>
    <message>
        <source>Print:</source>
        <translation>Print:</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Choose…</translation>
    </message>
    <message>
        <source>Setup:</source>
        <translation>Setup:</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>How long one robot unit is on paper: a marker of size s is printed s × this</source>
        <translation>How long one robot unit is on paper: a marker of size s is printed s × this</translation>
    </message>
    <message>
        <source>One robot unit:</source>
        <translation>One robot unit:</translation>
    </message>
    <message>
        <source>Board:</source>
        <translation>Board:</translation>
    </message>
    <message>
        <source>PDF (vector, A4 pages)</source>
        <translation>PDF (vector, A4 pages)</translation>
    </message>
    <message>
        <source>PNG (one picture a page)</source>
        <translation>PNG (one picture a page)</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <source>Resolution:</source>
        <translation>Resolution:</translation>
    </message>
    <message>
        <source>markers.pdf</source>
        <translation>markers.pdf</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>File:</translation>
    </message>
    <message>
        <source>Each page has a 100 mm bar: print at 100 % (no fit to page) and measure it.</source>
        <translation>Each page has a 100 mm bar: print at 100 % (no fit to page) and measure it.</translation>
    </message>
    <message>
        <source>Write</source>
        <translation>Write</translation>
    </message>
    <message>
        <source>The robot is in %1.</source>
        <translation>The robot is in %1.</translation>
    </message>
    <message>
        <source>The robot&apos;s units are “%1”: give how many millimetres one of them is.</source>
        <translation>The robot&apos;s units are “%1”: give how many millimetres one of them is.</translation>
    </message>
    <message>
        <source>Camera setup</source>
        <translation>Camera setup</translation>
    </message>
    <message>
        <source>Camera setup (*.json);;All files (*)</source>
        <translation>Camera setup (*.json);;All files (*)</translation>
    </message>
    <message>
        <source>Write the sheet</source>
        <translation>Write the sheet</translation>
    </message>
    <message>
        <source>PNG pictures (*.png)</source>
        <translation>PNG pictures (*.png)</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>No setup: choose the setup file whose markers to print.</source>
        <translation>No setup: choose the setup file whose markers to print.</translation>
    </message>
    <message>
        <source>%1 markers: base %2; platform %3.</source>
        <translation>%1 markers: base %2; platform %3.</translation>
    </message>
    <message>
        <source>A sheet is being written.</source>
        <translation>A sheet is being written.</translation>
    </message>
    <message>
        <source>Give the file to write.</source>
        <translation>Give the file to write.</translation>
    </message>
    <message>
        <source>The file must end in .pdf or .png.</source>
        <translation>The file must end in .pdf or .png.</translation>
    </message>
    <message>
        <source>The folder %1 does not exist.</source>
        <translation>The folder %1 does not exist.</translation>
    </message>
    <message>
        <source>Choose the setup file whose markers to print.</source>
        <translation>Choose the setup file whose markers to print.</translation>
    </message>
    <message>
        <source>%1 markers</source>
        <translation>%1 markers</translation>
    </message>
    <message>
        <source>the ChArUco board %1×%2</source>
        <translation>the ChArUco board %1×%2</translation>
    </message>
    <message>
        <source>Not written: %1</source>
        <translation>Not written: %1</translation>
    </message>
    <message>
        <source>Writing %1…</source>
        <translation>Writing %1…</translation>
    </message>
    <message>
        <source>%1 × %2 mm</source>
        <translation>%1 × %2 mm</translation>
    </message>
    <message>
        <source>, %1 dpi</source>
        <translation>, %1 dpi</translation>
    </message>
    <message>
        <source>Wrote %1 at true scale (%2): %3. Read back: pages %4, every marker decoded (%5).</source>
        <translation>Wrote %1 at true scale (%2): %3. Read back: pages %4, every marker decoded (%5).</translation>
    </message>
</context>
<context>
    <name>rrr::NamedPoseList</name>
    <message>
        <source>A pose needs a name.</source>
        <translation>A pose needs a name.</translation>
    </message>
    <message>
        <source>There is already a pose named “%1”.</source>
        <translation>There is already a pose named “%1”.</translation>
    </message>
    <message>
        <source>There is no pose %1.</source>
        <translation>There is no pose %1.</translation>
    </message>
    <message>
        <source>The pose “%1” cannot be reached by this robot in working mode %2.</source>
        <translation>The pose “%1” cannot be reached by this robot in working mode %2.</translation>
    </message>
    <message>
        <source>The pose is not a number.</source>
        <translation>The pose is not a number.</translation>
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
        <translation>Store pose</translation>
    </message>
    <message>
        <source>Keep the present pose and working mode under a name</source>
        <translation>Keep the present pose and working mode under a name</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>Go to</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Rename</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Delete</translation>
    </message>
    <message>
        <source>(%1, %2, %3°) in working mode %4</source>
        <translation>(%1, %2, %3°) in working mode %4</translation>
    </message>
</context>
<context>
    <name>rrr::PathCsv</name>
    <message>
        <source>Cannot write “%1”: %2</source>
        <translation>Cannot write “%1”: %2</translation>
    </message>
    <message>
        <source>Writing “%1” failed: %2</source>
        <translation>Writing “%1” failed: %2</translation>
    </message>
    <message>
        <source>“%1” reads back %2 rows, %3 were written.</source>
        <translation>“%1” reads back %2 rows, %3 were written.</translation>
    </message>
</context>
<context>
    <name>rrr::PathModel</name>
    <message>
        <source>No placement of the drawing passes the check at any scale.</source>
        <translation>No placement of the drawing passes the check at any scale.</translation>
    </message>
    <message>
        <source>The placement is not valid (the scale must be above 0).</source>
        <translation>The placement is not valid (the scale must be above 0).</translation>
    </message>
    <message>
        <source>Cannot read the path file “%1”: %2</source>
        <translation>Cannot read the path file “%1”: %2</translation>
    </message>
    <message>
        <source>Waypoint %1 is not a number.</source>
        <translation>Waypoint %1 is not a number.</translation>
    </message>
    <message>
        <source>The waypoints need at least two different points.</source>
        <translation>The waypoints need at least two different points.</translation>
    </message>
    <message>
        <source>A value of the shape is not a number.</source>
        <translation>A value of the shape is not a number.</translation>
    </message>
    <message>
        <source>The line starts where it ends.</source>
        <translation>The line starts where it ends.</translation>
    </message>
    <message>
        <source>The radius must be above 0.</source>
        <translation>The radius must be above 0.</translation>
    </message>
    <message>
        <source>The arc&apos;s sweep must not be 0.</source>
        <translation>The arc&apos;s sweep must not be 0.</translation>
    </message>
    <message>
        <source>The rectangle&apos;s width and height must be above 0.</source>
        <translation>The rectangle&apos;s width and height must be above 0.</translation>
    </message>
    <message>
        <source>A polygon needs at least 3 sides.</source>
        <translation>A polygon needs at least 3 sides.</translation>
    </message>
    <message>
        <source>The shape is not valid: %1</source>
        <translation>The shape is not valid: %1</translation>
    </message>
    <message>
        <source>segment %1 (line %2)</source>
        <translation>segment %1 (line %2)</translation>
    </message>
    <message>
        <source>segment %1</source>
        <translation>segment %1</translation>
    </message>
    <message>
        <source>Constant feed: %1 has no feed; give a feed.</source>
        <translation>Constant feed: %1 has no feed; give a feed.</translation>
    </message>
    <message>
        <source>The path is too long to be timed.</source>
        <translation>The path is too long to be timed.</translation>
    </message>
    <message>
        <source>The path cannot be timed at %1.</source>
        <translation>The path cannot be timed at %1.</translation>
    </message>
    <message>
        <source>The timing limits are not valid (each must be above 0).</source>
        <translation>The timing limits are not valid (each must be above 0).</translation>
    </message>
    <message>
        <source>The trajectory (%1 s) is too long to be sampled.</source>
        <translation>The trajectory (%1 s) is too long to be sampled.</translation>
    </message>
    <message>
        <source>chain %1 cannot reach its platform joint (off by %2 %3)</source>
        <translation>chain %1 cannot reach its platform joint (off by %2 %3)</translation>
    </message>
    <message>
        <source>near a type I singularity: chain %1 closeness %2 &lt; %3</source>
        <translation>near a type I singularity: chain %1 closeness %2 &lt; %3</translation>
    </message>
    <message>
        <source>near a type II singularity: closeness %1 &lt; %2</source>
        <translation>near a type II singularity: closeness %1 &lt; %2</translation>
    </message>
    <message>
        <source>crank %1 at %2° is outside its limit %3°</source>
        <translation>crank %1 at %2° is outside its limit %3°</translation>
    </message>
    <message>
        <source>crank %1 turns at %2°/s, over its limit %3°/s</source>
        <translation>crank %1 turns at %2°/s, over its limit %3°/s</translation>
    </message>
    <message>
        <source>crank %1 accelerates at %2°/s², over its limit %3°/s²</source>
        <translation>crank %1 accelerates at %2°/s², over its limit %3°/s²</translation>
    </message>
    <message>
        <source>at %1 %2 along the path (segment %3</source>
        <translation>at %1 %2 along the path (segment %3</translation>
    </message>
    <message>
        <source>, line %1</source>
        <translation>, line %1</translation>
    </message>
    <message>
        <source>, t = %1 s</source>
        <translation>, t = %1 s</translation>
    </message>
    <message>
        <source>Fails %1: %2.</source>
        <translation>Fails %1: %2.</translation>
    </message>
    <message>
        <source>There is no drawing to fit: import a file first.</source>
        <translation>There is no drawing to fit: import a file first.</translation>
    </message>
    <message>
        <source>The margin must be 0 or more.</source>
        <translation>The margin must be 0 or more.</translation>
    </message>
</context>
<context>
    <name>rrr::PathPanel</name>
    <message>
        <source>Fit to the workspace</source>
        <translation>Fit to the workspace</translation>
    </message>
    <message>
        <source>Fitted: scale %1, origin at %2, %3, rotation %4°</source>
        <translation>Fitted: scale %1, origin at %2, %3, rotation %4°</translation>
    </message>
    <message>
        <source>Ignored: %1</source>
        <translation>Ignored: %1</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Path</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>Shape</translation>
    </message>
    <message>
        <source>Waypoints</source>
        <translation>Waypoints</translation>
    </message>
    <message>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>Line</translation>
    </message>
    <message>
        <source>Arc</source>
        <translation>Arc</translation>
    </message>
    <message>
        <source>Circle</source>
        <translation>Circle</translation>
    </message>
    <message>
        <source>Rectangle</source>
        <translation>Rectangle</translation>
    </message>
    <message>
        <source>Regular polygon</source>
        <translation>Regular polygon</translation>
    </message>
    <message>
        <source>Counter-clockwise</source>
        <translation>Counter-clockwise</translation>
    </message>
    <message>
        <source>φ changes along the shape</source>
        <translation>φ changes along the shape</translation>
    </message>
    <message>
        <source>Centre X</source>
        <translation>Centre X</translation>
    </message>
    <message>
        <source>Centre Y</source>
        <translation>Centre Y</translation>
    </message>
    <message>
        <source>From X</source>
        <translation>From X</translation>
    </message>
    <message>
        <source>From Y</source>
        <translation>From Y</translation>
    </message>
    <message>
        <source>To X</source>
        <translation>To X</translation>
    </message>
    <message>
        <source>To Y</source>
        <translation>To Y</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Width</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Height</translation>
    </message>
    <message>
        <source>Sides</source>
        <translation>Sides</translation>
    </message>
    <message>
        <source>Start angle</source>
        <translation>Start angle</translation>
    </message>
    <message>
        <source>Sweep</source>
        <translation>Sweep</translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation>Rotation</translation>
    </message>
    <message>
        <source>φ at the start</source>
        <translation>φ at the start</translation>
    </message>
    <message>
        <source>φ at the end</source>
        <translation>φ at the end</translation>
    </message>
    <message>
        <source>Direction of the first point from the centre, from +x, counter-clockwise</source>
        <translation>Direction of the first point from the centre, from +x, counter-clockwise</translation>
    </message>
    <message>
        <source>Angle the arc turns through: positive counter-clockwise, negative clockwise</source>
        <translation>Angle the arc turns through: positive counter-clockwise, negative clockwise</translation>
    </message>
    <message>
        <source>Create</source>
        <translation>Create</translation>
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
        <translation>Add row</translation>
    </message>
    <message>
        <source>Remove row</source>
        <translation>Remove row</translation>
    </message>
    <message>
        <source>Use waypoints</source>
        <translation>Use waypoints</translation>
    </message>
    <message>
        <source>Import file…</source>
        <translation>Import file…</translation>
    </message>
    <message>
        <source>G-code (.gcode, .nc, .ngc), waypoints (.csv), path JSON (.json) or an SVG drawing (.svg)</source>
        <translation>G-code (.gcode, .nc, .ngc), waypoints (.csv), path JSON (.json) or an SVG drawing (.svg)</translation>
    </message>
    <message>
        <source>Mode and timing</source>
        <translation>Mode and timing</translation>
    </message>
    <message>
        <source>Robot&apos;s present mode</source>
        <translation>Robot&apos;s present mode</translation>
    </message>
    <message>
        <source>The working mode the whole path is followed in</source>
        <translation>The working mode the whole path is followed in</translation>
    </message>
    <message>
        <source>Working mode</source>
        <translation>Working mode</translation>
    </message>
    <message>
        <source>Time-optimal</source>
        <translation>Time-optimal</translation>
    </message>
    <message>
        <source>Constant feed</source>
        <translation>Constant feed</translation>
    </message>
    <message>
        <source>Time-optimal: as fast as the crank limits allow (and the feed, if given). Constant feed: every segment at its feed.</source>
        <translation>Time-optimal: as fast as the crank limits allow (and the feed, if given). Constant feed: every segment at its feed.</translation>
    </message>
    <message>
        <source>Timing</source>
        <translation>Timing</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>Path speed in robot units per minute (0: none); G-code F words also count</source>
        <translation>Path speed in robot units per minute (0: none); G-code F words also count</translation>
    </message>
    <message>
        <source>Feed</source>
        <translation>Feed</translation>
    </message>
    <message>
        <source>Crank speed limit of every motor</source>
        <translation>Crank speed limit of every motor</translation>
    </message>
    <message>
        <source>Crank acceleration limit of every motor</source>
        <translation>Crank acceleration limit of every motor</translation>
    </message>
    <message>
        <source>Crank speed</source>
        <translation>Crank speed</translation>
    </message>
    <message>
        <source>Crank acceleration</source>
        <translation>Crank acceleration</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trajectory</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Length</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Samples</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Export CSV…</translation>
    </message>
    <message>
        <source>One row per sample: t, s, x, y, φ, θ1…θ6, their rates and accelerations, both closenesses</source>
        <translation>One row per sample: t, s, x, y, φ, θ1…θ6, their rates and accelerations, both closenesses</translation>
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
        <translation>Waypoint row %1, column %2: not a number.</translation>
    </message>
    <message>
        <source>Import path</source>
        <translation>Import path</translation>
    </message>
    <message>
        <source>Path files (*.gcode *.nc *.ngc *.csv *.json *.svg);;All files (*)</source>
        <translation>Path files (*.gcode *.nc *.ngc *.csv *.json *.svg);;All files (*)</translation>
    </message>
    <message>
        <source>There is no trajectory to export.</source>
        <translation>There is no trajectory to export.</translation>
    </message>
    <message>
        <source>Export samples</source>
        <translation>Export samples</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV files (*.csv)</translation>
    </message>
    <message>
        <source>No file was chosen.</source>
        <translation>No file was chosen.</translation>
    </message>
    <message>
        <source>Robot&apos;s present mode (%1)</source>
        <translation>Robot&apos;s present mode (%1)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 at %2 Hz</source>
        <translation>%1 at %2 Hz</translation>
    </message>
    <message>
        <source>No path yet: create a shape, enter waypoints or import a file.</source>
        <translation>No path yet: create a shape, enter waypoints or import a file.</translation>
    </message>
    <message>
        <source>The robot can follow this path in working mode %1.</source>
        <translation>The robot can follow this path in working mode %1.</translation>
    </message>
    <message>
        <source>Export video…</source>
        <translation>Export video…</translation>
    </message>
    <message>
        <source>The animation as MP4 (or AVI), at a chosen size and frame rate</source>
        <translation>The animation as MP4 (or AVI), at a chosen size and frame rate</translation>
    </message>
    <message>
        <source>A video is being written already.</source>
        <translation>A video is being written already.</translation>
    </message>
    <message>
        <source>From the file&apos;s words (M3/M5, M300 servo, laser S, Z)</source>
        <translation>From the file&apos;s words (M3/M5, M300 servo, laser S, Z)</translation>
    </message>
    <message>
        <source>Z (Z ≤ 0 down)</source>
        <translation>Z (Z ≤ 0 down)</translation>
    </message>
    <message>
        <source>How the G-code file moves the pen: chosen from the file&apos;s own words, or always a Z word (Z ≤ 0 down, Z &gt; 0 up); the file is read again when this changes</source>
        <translation>How the G-code file moves the pen: chosen from the file&apos;s own words, or always a Z word (Z ≤ 0 down, Z &gt; 0 up); the file is read again when this changes</translation>
    </message>
    <message>
        <source>Pen</source>
        <translation>Pen</translation>
    </message>
    <message>
        <source>Where the file&apos;s origin goes on the robot&apos;s plane</source>
        <translation>Where the file&apos;s origin goes on the robot&apos;s plane</translation>
    </message>
    <message>
        <source>The drawing&apos;s rotation about its origin, counter-clockwise</source>
        <translation>The drawing&apos;s rotation about its origin, counter-clockwise</translation>
    </message>
    <message>
        <source>The drawing&apos;s scale about its origin (above 0; it never mirrors)</source>
        <translation>The drawing&apos;s scale about its origin (above 0; it never mirrors)</translation>
    </message>
    <message>
        <source>Origin X</source>
        <translation>Origin X</translation>
    </message>
    <message>
        <source>Origin Y</source>
        <translation>Origin Y</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Scale</translation>
    </message>
    <message>
        <source>Places the drawing at the largest scale, and the position and rotation, at which the whole drawing passes the check</source>
        <translation>Places the drawing at the largest scale, and the position and rotation, at which the whole drawing passes the check</translation>
    </message>
    <message>
        <source>%1 is out of range for this field (%2 to %3).</source>
        <translation>%1 is out of range for this field (%2 to %3).</translation>
    </message>
</context>
<context>
    <name>rrr::PathPlots</name>
    <message>
        <source>Angles</source>
        <translation>Angles</translation>
    </message>
    <message>
        <source>Rates</source>
        <translation>Rates</translation>
    </message>
    <message>
        <source>Accelerations</source>
        <translation>Accelerations</translation>
    </message>
    <message>
        <source>Closeness</source>
        <translation>Closeness</translation>
    </message>
    <message>
        <source>No trajectory: create a path or import one in the Path dock.</source>
        <translation>No trajectory: create a path or import one in the Path dock.</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>+speed limit</source>
        <translation>+speed limit</translation>
    </message>
    <message>
        <source>−speed limit</source>
        <translation>−speed limit</translation>
    </message>
    <message>
        <source>+acceleration limit</source>
        <translation>+acceleration limit</translation>
    </message>
    <message>
        <source>−acceleration limit</source>
        <translation>−acceleration limit</translation>
    </message>
    <message>
        <source>closeness</source>
        <translation>closeness</translation>
    </message>
    <message>
        <source>type I</source>
        <translation>type I</translation>
    </message>
    <message>
        <source>type II</source>
        <translation>type II</translation>
    </message>
    <message>
        <source>threshold %1</source>
        <translation>threshold %1</translation>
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
        <translation>Run on machine</translation>
    </message>
    <message>
        <source>Moves the machine to the path&apos;s start along a checked crank path, then runs the timed path (the Machine dock&apos;s connection, limits and E-stop)</source>
        <translation>Moves the machine to the path&apos;s start along a checked crank path, then runs the timed path (the Machine dock&apos;s connection, limits and E-stop)</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Hold</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Decelerates and drops the rest of the run</source>
        <translation>Decelerates and drops the rest of the run</translation>
    </message>
    <message>
        <source>A run is in progress.</source>
        <translation>A run is in progress.</translation>
    </message>
    <message>
        <source>There is no path to run.</source>
        <translation>There is no path to run.</translation>
    </message>
    <message>
        <source>The path has no trajectory: %1</source>
        <translation>The path has no trajectory: %1</translation>
    </message>
    <message>
        <source>The path fails its check, so it is not run: %1</source>
        <translation>The path fails its check, so it is not run: %1</translation>
    </message>
    <message>
        <source>The path has no trajectory.</source>
        <translation>The path has no trajectory.</translation>
    </message>
    <message>
        <source>Run refused: %1</source>
        <translation>Run refused: %1</translation>
    </message>
    <message>
        <source>Moving to the path&apos;s start…</source>
        <translation>Moving to the path&apos;s start…</translation>
    </message>
    <message>
        <source>Segment %1 of %2 · %3 s of %4 s</source>
        <translation>Segment %1 of %2 · %3 s of %4 s</translation>
    </message>
    <message>
        <source> · path segment %1</source>
        <translation> · path segment %1</translation>
    </message>
    <message>
        <source>, line %1</source>
        <translation>, line %1</translation>
    </message>
    <message>
        <source>Run done: the machine is idle at the path&apos;s last point (%1 s, %2 segments).</source>
        <translation>Run done: the machine is idle at the path&apos;s last point (%1 s, %2 segments).</translation>
    </message>
    <message>
        <source>Run cancelled</source>
        <translation>Run cancelled</translation>
    </message>
    <message>
        <source>Run stopped</source>
        <translation>Run stopped</translation>
    </message>
    <message>
        <source>Run aborted</source>
        <translation>Run aborted</translation>
    </message>
    <message>
        <source>Run lost</source>
        <translation>Run lost</translation>
    </message>
    <message>
        <source>no reason given</source>
        <translation>no reason given</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Held: Resume goes on, Cancel drops the rest.</source>
        <translation>Held: Resume goes on, Cancel drops the rest.</translation>
    </message>
    <message>
        <source>Ready: %1 s on %2.</source>
        <translation>Ready: %1 s on %2.</translation>
    </message>
    <message>
        <source>Resume refused: %1</source>
        <translation>Resume refused: %1</translation>
    </message>
    <message>
        <source>Paused at the program pause (M0/M1) on line %1: the machine is idle there with the pen up. Resume goes on; Cancel or the E-stop end the run.</source>
        <translation>Paused at the program pause (M0/M1) on line %1: the machine is idle there with the pen up. Resume goes on; Cancel or the E-stop end the run.</translation>
    </message>
    <message>
        <source>Paused at line %1: Resume goes on, Cancel ends the run.</source>
        <translation>Paused at line %1: Resume goes on, Cancel ends the run.</translation>
    </message>
    <message>
        <source>Ready: %1 s on %2; the run pauses at each M0/M1 (%3 in the path).</source>
        <translation>Ready: %1 s on %2; the run pauses at each M0/M1 (%3 in the path).</translation>
    </message>
</context>
<context>
    <name>rrr::PathTimeline</name>
    <message>
        <source>Play</source>
        <translation>Play</translation>
    </message>
    <message>
        <source>Back to the start</source>
        <translation>Back to the start</translation>
    </message>
    <message>
        <source>One frame back</source>
        <translation>One frame back</translation>
    </message>
    <message>
        <source>One frame forward</source>
        <translation>One frame forward</translation>
    </message>
    <message>
        <source>Drag to scrub along the path</source>
        <translation>Drag to scrub along the path</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>Playback speed</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>Loop</translation>
    </message>
    <message>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
</context>
<context>
    <name>rrr::PausedRun</name>
    <message>
        <source>a run is in progress</source>
        <translation>a run is in progress</translation>
    </message>
    <message>
        <source>the path has no trajectory</source>
        <translation>the path has no trajectory</translation>
    </message>
    <message>
        <source>the run is not paused</source>
        <translation>the run is not paused</translation>
    </message>
    <message>
        <source>cancelled at the pause</source>
        <translation>cancelled at the pause</translation>
    </message>
    <message>
        <source>E-stop at the pause</source>
        <translation>E-stop at the pause</translation>
    </message>
</context>
<context>
    <name>rrr::RobotCalibrationDialog</name>
    <message>
        <source>Calibrate robot</source>
        <translation>Calibrate robot</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Samples</translation>
    </message>
    <message>
        <source>Take sample</source>
        <translation>Take sample</translation>
    </message>
    <message>
        <source>The machine&apos;s present commanded cranks and a fresh camera measurement</source>
        <translation>The machine&apos;s present commanded cranks and a fresh camera measurement</translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation>Remove selected</translation>
    </message>
    <message>
        <source>Load samples…</source>
        <translation>Load samples…</translation>
    </message>
    <message>
        <source>Save samples…</source>
        <translation>Save samples…</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>Collect automatically</source>
        <translation>Collect automatically</translation>
    </message>
    <message>
        <source>Visit poses spread over the workspace for identification, measuring each</source>
        <translation>Visit poses spread over the workspace for identification, measuring each</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>%v of %m poses</source>
        <translation>%v of %m poses</translation>
    </message>
    <message>
        <source>Poses:</source>
        <translation>Poses:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Speed:</translation>
    </message>
    <message>
        <source>Identification</source>
        <translation>Identification</translation>
    </message>
    <message>
        <source>Identify</source>
        <translation>Identify</translation>
    </message>
    <message>
        <source>Save calibrated robot as…</source>
        <translation>Save calibrated robot as…</translation>
    </message>
    <message>
        <source>Use in the studio</source>
        <translation>Use in the studio</translation>
    </message>
    <message>
        <source>Load the calibrated robot into the document (Edit → Undo takes it back)</source>
        <translation>Load the calibrated robot into the document (Edit → Undo takes it back)</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Nominal</source>
        <translation>Nominal</translation>
    </message>
    <message>
        <source>Identified</source>
        <translation>Identified</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Change</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <source>Load samples</source>
        <translation>Load samples</translation>
    </message>
    <message>
        <source>Samples (*.csv);;All files (*)</source>
        <translation>Samples (*.csv);;All files (*)</translation>
    </message>
    <message>
        <source>Save samples</source>
        <translation>Save samples</translation>
    </message>
    <message>
        <source>Samples (*.csv)</source>
        <translation>Samples (*.csv)</translation>
    </message>
    <message>
        <source>Save calibrated robot as</source>
        <translation>Save calibrated robot as</translation>
    </message>
    <message>
        <source>Robot files (*.json)</source>
        <translation>Robot files (*.json)</translation>
    </message>
    <message>
        <source>Sample %1 taken.</source>
        <translation>Sample %1 taken.</translation>
    </message>
    <message>
        <source>Visiting the planned poses: %1…</source>
        <translation>Visiting the planned poses: %1…</translation>
    </message>
    <message>
        <source>Identified from %1 samples.</source>
        <translation>Identified from %1 samples.</translation>
    </message>
    <message>
        <source>The identification failed: %1</source>
        <translation>The identification failed: %1</translation>
    </message>
    <message>
        <source>No sample taken: %1</source>
        <translation>No sample taken: %1</translation>
    </message>
    <message>
        <source>Measuring…</source>
        <translation>Measuring…</translation>
    </message>
    <message>
        <source>Cannot collect: %1</source>
        <translation>Cannot collect: %1</translation>
    </message>
    <message>
        <source>Planning the poses…</source>
        <translation>Planning the poses…</translation>
    </message>
    <message>
        <source>Planning the poses… (no camera pose yet: the camera&apos;s view is not checked)</source>
        <translation>Planning the poses… (no camera pose yet: the camera&apos;s view is not checked)</translation>
    </message>
    <message>
        <source>Cannot identify: %1</source>
        <translation>Cannot identify: %1</translation>
    </message>
    <message>
        <source>Identifying…</source>
        <translation>Identifying…</translation>
    </message>
    <message>
        <source>Loaded %1 samples from %2.</source>
        <translation>Loaded %1 samples from %2.</translation>
    </message>
    <message>
        <source>%1 samples of %2</source>
        <translation>%1 samples of %2</translation>
    </message>
    <message>
        <source>Saved %1 samples to %2 (read back).</source>
        <translation>Saved %1 samples to %2 (read back).</translation>
    </message>
    <message>
        <source>Saved the calibrated robot to %1 (read back).</source>
        <translation>Saved the calibrated robot to %1 (read back).</translation>
    </message>
    <message>
        <source>identify the robot first</source>
        <translation>identify the robot first</translation>
    </message>
    <message>
        <source>Cannot use it: %1</source>
        <translation>Cannot use it: %1</translation>
    </message>
    <message>
        <source>the model refused the robot</source>
        <translation>the model refused the robot</translation>
    </message>
    <message>
        <source>The studio now uses the calibrated robot (Edit → Undo takes it back).</source>
        <translation>The studio now uses the calibrated robot (Edit → Undo takes it back).</translation>
    </message>
    <message>
        <source>The studio now uses the calibrated robot, at its home pose: it does not reach the pose it was at (Edit → Undo takes it back).</source>
        <translation>The studio now uses the calibrated robot, at its home pose: it does not reach the pose it was at (Edit → Undo takes it back).</translation>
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
        <translation>%1 (by hand)</translation>
    </message>
    <message>
        <source>%1 (pose %2)</source>
        <translation>%1 (pose %2)</translation>
    </message>
    <message>
        <source>%1 (file)</source>
        <translation>%1 (file)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Not identified yet: take or load at least %1 samples (30 or more spread over the workspace are better), then Identify.</source>
        <translation>Not identified yet: take or load at least %1 samples (30 or more spread over the workspace are better), then Identify.</translation>
    </message>
    <message>
        <source>identified</source>
        <translation>identified</translation>
    </message>
    <message>
        <source>fixed (not identifiable)</source>
        <translation>fixed (not identifiable)</translation>
    </message>
    <message>
        <source>%1 of %2 parameters identified; the identification Jacobian has rank %1 and condition %3%4.</source>
        <translation>%1 of %2 parameters identified; the identification Jacobian has rank %1 and condition %3%4.</translation>
    </message>
    <message>
        <source> (weighted by the samples&apos; pose covariance)</source>
        <translation> (weighted by the samples&apos; pose covariance)</translation>
    </message>
    <message>
        <source>Pose error before: RMS %1 %2, %3°; max %4 %2, %5°.</source>
        <translation>Pose error before: RMS %1 %2, %3°; max %4 %2, %5°.</translation>
    </message>
    <message>
        <source>Pose error after: RMS %1 %2, %3°; max %4 %2, %5°.</source>
        <translation>Pose error after: RMS %1 %2, %3°; max %4 %2, %5°.</translation>
    </message>
    <message>
        <source>Samples without an assembly mode: %1 before, %2 after.</source>
        <translation>Samples without an assembly mode: %1 before, %2 after.</translation>
    </message>
    <message>
        <source>Closure residual RMS: %1 → %2 %3.</source>
        <translation>Closure residual RMS: %1 → %2 %3.</translation>
    </message>
    <message>
        <source>Crank zero offsets (real = commanded + offset): %1°, %2°, %3° — a robot file has no place for them: apply them with Set zero.</source>
        <translation>Crank zero offsets (real = commanded + offset): %1°, %2°, %3° — a robot file has no place for them: apply them with Set zero.</translation>
    </message>
    <message>
        <source>Computed in %1 ms.</source>
        <translation>Computed in %1 ms.</translation>
    </message>
    <message>
        <source>Not now: %1</source>
        <translation>Not now: %1</translation>
    </message>
    <message>
        <source>no machine</source>
        <translation>no machine</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>not connected</translation>
    </message>
    <message>
        <source>, not zeroed</source>
        <translation>, not zeroed</translation>
    </message>
    <message>
        <source>no camera</source>
        <translation>no camera</translation>
    </message>
    <message>
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>starting</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>paused</translation>
    </message>
    <message>
        <source>not running (start it in the Camera dock)</source>
        <translation>not running (start it in the Camera dock)</translation>
    </message>
    <message>
        <source>ready</source>
        <translation>ready</translation>
    </message>
    <message>
        <source>Robot: %1 (nominal geometry). Machine: %2. Camera: %3. Collection working mode: %4.</source>
        <translation>Robot: %1 (nominal geometry). Machine: %2. Camera: %3. Collection working mode: %4.</translation>
    </message>
</context>
<context>
    <name>rrr::RobotCalibrator</name>
    <message>
        <source>wait until the present task ends</source>
        <translation>wait until the present task ends</translation>
    </message>
    <message>
        <source>there is no machine</source>
        <translation>there is no machine</translation>
    </message>
    <message>
        <source>there is no camera</source>
        <translation>there is no camera</translation>
    </message>
    <message>
        <source>the machine does not stand at its commanded position</source>
        <translation>the machine does not stand at its commanded position</translation>
    </message>
    <message>
        <source>No sample taken: %1</source>
        <translation>No sample taken: %1</translation>
    </message>
    <message>
        <source>No sample taken: the machine moved while the camera measured</source>
        <translation>No sample taken: the machine moved while the camera measured</translation>
    </message>
    <message>
        <source>the number of poses must be from %1 to 1000</source>
        <translation>the number of poses must be from %1 to 1000</translation>
    </message>
    <message>
        <source>the crank speed must be from 0.1 to 10000 °/s</source>
        <translation>the crank speed must be from 0.1 to 10000 °/s</translation>
    </message>
    <message>
        <source>Cancelled before the first move; no samples taken.</source>
        <translation>Cancelled before the first move; no samples taken.</translation>
    </message>
    <message>
        <source>No poses to visit: %1</source>
        <translation>No poses to visit: %1</translation>
    </message>
    <message>
        <source>The collection was refused: %1</source>
        <translation>The collection was refused: %1</translation>
    </message>
    <message>
        <source>Collected %1 samples.</source>
        <translation>Collected %1 samples.</translation>
    </message>
    <message>
        <source>Cancelled at pose %1; samples kept: %2.</source>
        <translation>Cancelled at pose %1; samples kept: %2.</translation>
    </message>
    <message>
        <source>Stopped at pose %1: %2; samples kept: %3.</source>
        <translation>Stopped at pose %1: %2; samples kept: %3.</translation>
    </message>
    <message>
        <source>the identification needs at least %1 samples; there are %2</source>
        <translation>the identification needs at least %1 samples; there are %2</translation>
    </message>
    <message>
        <source>Cannot read the samples:
%1</source>
        <translation>Cannot read the samples:
%1</translation>
    </message>
    <message>
        <source>Cannot save the samples:
%1</source>
        <translation>Cannot save the samples:
%1</translation>
    </message>
    <message>
        <source>Identify the robot first.</source>
        <translation>Identify the robot first.</translation>
    </message>
    <message>
        <source>Cannot save the calibrated robot:
%1</source>
        <translation>Cannot save the calibrated robot:
%1</translation>
    </message>
</context>
<context>
    <name>rrr::RobotError</name>
    <message>
        <source>missing</source>
        <translation>missing</translation>
    </message>
    <message>
        <source>must be a number, got %1</source>
        <translation>must be a number, got %1</translation>
    </message>
    <message>
        <source>must be finite</source>
        <translation>must be finite</translation>
    </message>
    <message>
        <source>must be an array of %1</source>
        <translation>must be an array of %1</translation>
    </message>
    <message>
        <source>must have %1 entries, has %2</source>
        <translation>must have %1 entries, has %2</translation>
    </message>
    <message>
        <source>must be a string</source>
        <translation>must be a string</translation>
    </message>
    <message>
        <source>given twice</source>
        <translation>given twice</translation>
    </message>
    <message>
        <source>not valid JSON (%1)</source>
        <translation>not valid JSON (%1)</translation>
    </message>
    <message>
        <source>must hold a JSON object</source>
        <translation>must hold a JSON object</translation>
    </message>
    <message>
        <source>unknown key</source>
        <translation>unknown key</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is a directory, not a robot file</source>
        <translation>&apos;%1&apos; is a directory, not a robot file</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;</source>
        <translation>cannot open &apos;%1&apos;</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos;</source>
        <translation>cannot read &apos;%1&apos;</translation>
    </message>
    <message>
        <source>unknown preset &apos;%1&apos; (presets: %2; or give a .json file path)</source>
        <translation>unknown preset &apos;%1&apos; (presets: %2; or give a .json file path)</translation>
    </message>
    <message>
        <source>must be finite numbers</source>
        <translation>must be finite numbers</translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation>must be a finite number</translation>
    </message>
    <message>
        <source>must be positive</source>
        <translation>must be positive</translation>
    </message>
    <message>
        <source>too small for a robot of this size</source>
        <translation>too small for a robot of this size</translation>
    </message>
    <message>
        <source>coincides with %1</source>
        <translation>coincides with %1</translation>
    </message>
    <message>
        <source>joints are collinear or coincide (degenerate platform)</source>
        <translation>joints are collinear or coincide (degenerate platform)</translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <translation>%1 (in %2)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a regular file</source>
        <translation>&apos;%1&apos; is not a regular file</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is larger than 1 MiB, too large for a robot file</source>
        <translation>&apos;%1&apos; is larger than 1 MiB, too large for a robot file</translation>
    </message>
    <message>
        <source>coordinates must be at most 1e100 in magnitude (rescale the units)</source>
        <translation>coordinates must be at most 1e100 in magnitude (rescale the units)</translation>
    </message>
    <message>
        <source>must be between 1e-100 and 1e100 (rescale the units)</source>
        <translation>must be between 1e-100 and 1e100 (rescale the units)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; does not read back as written</source>
        <translation>&apos;%1&apos; does not read back as written</translation>
    </message>
    <message>
        <source>must be an object of named [x, y] points</source>
        <translation>must be an object of named [x, y] points</translation>
    </message>
    <message>
        <source>nested deeper than %1 levels</source>
        <translation>nested deeper than %1 levels</translation>
    </message>
    <message>
        <source>must be a JSON object</source>
        <translation>must be a JSON object</translation>
    </message>
    <message>
        <source>must be true or false, got %1</source>
        <translation>must be true or false, got %1</translation>
    </message>
    <message>
        <source>must be an integer, got %1</source>
        <translation>must be an integer, got %1</translation>
    </message>
    <message>
        <source>must be between %1 and %2</source>
        <translation>must be between %1 and %2</translation>
    </message>
    <message>
        <source>must be a working mode such as &quot;+-+&quot;</source>
        <translation>must be a working mode such as &quot;+-+&quot;</translation>
    </message>
    <message>
        <source>must be line, arc, circle, rectangle or polygon, not &apos;%1&apos;</source>
        <translation>must be line, arc, circle, rectangle or polygon, not &apos;%1&apos;</translation>
    </message>
    <message>
        <source>must be a whole number from 3 to 1000</source>
        <translation>must be a whole number from 3 to 1000</translation>
    </message>
    <message>
        <source>must be an array of [x, y, phi]</source>
        <translation>must be an array of [x, y, phi]</translation>
    </message>
    <message>
        <source>has more than %1 entries</source>
        <translation>has more than %1 entries</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>must not be empty</translation>
    </message>
    <message>
        <source>must be none, shape, waypoints or file, not &apos;%1&apos;</source>
        <translation>must be none, shape, waypoints or file, not &apos;%1&apos;</translation>
    </message>
    <message>
        <source>not used by the source &apos;%1&apos;</source>
        <translation>not used by the source &apos;%1&apos;</translation>
    </message>
    <message>
        <source>must be optimal or feed, not &apos;%1&apos;</source>
        <translation>must be optimal or feed, not &apos;%1&apos;</translation>
    </message>
    <message>
        <source>is longer than %1 bytes</source>
        <translation>is longer than %1 bytes</translation>
    </message>
    <message>
        <source>is larger than %1 bytes</source>
        <translation>is larger than %1 bytes</translation>
    </message>
    <message>
        <source>must be &quot;%1&quot;: this is not a session file</source>
        <translation>must be &quot;%1&quot;: this is not a session file</translation>
    </message>
    <message>
        <source>must be a whole number from 1</source>
        <translation>must be a whole number from 1</translation>
    </message>
    <message>
        <source>%1 is newer than this program reads (%2)</source>
        <translation>%1 is newer than this program reads (%2)</translation>
    </message>
    <message>
        <source>must be an array</source>
        <translation>must be an array</translation>
    </message>
    <message>
        <source>&apos;%1&apos; was written but does not read back: %2</source>
        <translation>&apos;%1&apos; was written but does not read back: %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is a directory, not %2</source>
        <translation>&apos;%1&apos; is a directory, not %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is too large for %2</source>
        <translation>&apos;%1&apos; is too large for %2</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;</source>
        <translation>cannot write &apos;%1&apos;</translation>
    </message>
    <message>
        <source>a tool point needs a name</source>
        <translation>a tool point needs a name</translation>
    </message>
    <message>
        <source>&quot;P&quot; is the platform&apos;s own point, not a tool name</source>
        <translation>&quot;P&quot; is the platform&apos;s own point, not a tool name</translation>
    </message>
    <message>
        <source>must be m (M3/M5) or z (Z too), not &apos;%1&apos;</source>
        <translation>must be m (M3/M5) or z (Z too), not &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the robot has no tool point &apos;%1&apos; (it has: %2)</source>
        <translation>the robot has no tool point &apos;%1&apos; (it has: %2)</translation>
    </message>
    <message>
        <source>must be from -1e6 to 1e6 degrees</source>
        <translation>must be from -1e6 to 1e6 degrees</translation>
    </message>
</context>
<context>
    <name>rrr::RobotModel</name>
    <message>
        <source>The robot “%1” cannot be assembled at its home pose.</source>
        <translation>The robot “%1” cannot be assembled at its home pose.</translation>
    </message>
    <message>
        <source>The pose is not a number.</source>
        <translation>The pose is not a number.</translation>
    </message>
    <message>
        <source>The system had no solution: the pose is not valid.</source>
        <translation>The system had no solution: the pose is not valid.</translation>
    </message>
    <message>
        <source>Working mode %1 cannot reach the current pose.</source>
        <translation>Working mode %1 cannot reach the current pose.</translation>
    </message>
    <message>
        <source>The crank angles are not numbers.</source>
        <translation>The crank angles are not numbers.</translation>
    </message>
    <message>
        <source>No solution was found: these cranks leave the platform free to move.</source>
        <translation>No solution was found: these cranks leave the platform free to move.</translation>
    </message>
    <message>
        <source>No solution was found: no assembly mode closes with these cranks.</source>
        <translation>No solution was found: no assembly mode closes with these cranks.</translation>
    </message>
    <message>
        <source>The crank angle is not a number.</source>
        <translation>The crank angle is not a number.</translation>
    </message>
    <message>
        <source>Chain %1</source>
        <translation>Chain %1</translation>
    </message>
    <message>
        <source>%1: turning further would cross a type-II singularity (change of assembly mode).</source>
        <translation>%1: turning further would cross a type-II singularity (change of assembly mode).</translation>
    </message>
    <message>
        <source>%1: the crank cannot turn there, no assembly mode is near the current one.</source>
        <translation>%1: the crank cannot turn there, no assembly mode is near the current one.</translation>
    </message>
    <message>
        <source>There is no assembly mode %1.</source>
        <translation>There is no assembly mode %1.</translation>
    </message>
    <message>
        <source>The system had no solution.</source>
        <translation>The system had no solution.</translation>
    </message>
    <message>
        <source>chain %1 is %2 %3 too far from its platform joint</source>
        <translation>chain %1 is %2 %3 too far from its platform joint</translation>
    </message>
    <message>
        <source>chain %1 is %2 %3 too close to its platform joint</source>
        <translation>chain %1 is %2 %3 too close to its platform joint</translation>
    </message>
    <message>
        <source>The system had no solution: %1.</source>
        <translation>The system had no solution: %1.</translation>
    </message>
    <message>
        <source>The edited robot cannot reach the present pose in working mode %1.</source>
        <translation>The edited robot cannot reach the present pose in working mode %1.</translation>
    </message>
    <message>
        <source>The robot has no tool point “%1” (it has %2).</source>
        <translation>The robot has no tool point “%1” (it has %2).</translation>
    </message>
</context>
<context>
    <name>rrr::RobotScene</name>
    <message>
        <source>Crank (θ1, θ3, θ5)</source>
        <translation>Crank (θ1, θ3, θ5)</translation>
    </message>
    <message>
        <source>Passive link (θ2, θ4, θ6)</source>
        <translation>Passive link (θ2, θ4, θ6)</translation>
    </message>
    <message>
        <source>Platform</source>
        <translation>Platform</translation>
    </message>
    <message>
        <source>P and platform axis φ</source>
        <translation>P and platform axis φ</translation>
    </message>
    <message>
        <source>Other assembly modes</source>
        <translation>Other assembly modes</translation>
    </message>
    <message>
        <source>Machine position</source>
        <translation>Machine position</translation>
    </message>
    <message>
        <source>Workspace at this φ</source>
        <translation>Workspace at this φ</translation>
    </message>
    <message>
        <source>Trace of P</source>
        <translation>Trace of P</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Path</translation>
    </message>
    <message>
        <source>Where the path fails</source>
        <translation>Where the path fails</translation>
    </message>
    <message>
        <source>Ink (pen down)</source>
        <translation>Ink (pen down)</translation>
    </message>
    <message>
        <source>Platform seen by the camera</source>
        <translation>Platform seen by the camera</translation>
    </message>
</context>
<context>
    <name>rrr::RobotView</name>
    <message>
        <source>Drag P to move the platform, the arrow tip to turn it, a crank tip to turn that crank, a waypoint square to move it.
A drawing: drag it to move it, a corner to scale it, the round knob to turn it (Shift: in 15° steps).
Wheel: zoom · Shift+wheel: turn the platform · drag empty space: pan</source>
        <translation>Drag P to move the platform, the arrow tip to turn it, a crank tip to turn that crank, a waypoint square to move it.
A drawing: drag it to move it, a corner to scale it, the round knob to turn it (Shift: in 15° steps).
Wheel: zoom · Shift+wheel: turn the platform · drag empty space: pan</translation>
    </message>
</context>
<context>
    <name>rrr::Session</name>
    <message>
        <source>pose: the robot “%1” cannot reach (%2, %3, %4°) in working mode %5</source>
        <translation>pose: the robot “%1” cannot reach (%2, %3, %4°) in working mode %5</translation>
    </message>
    <message>
        <source>pose: not a number</source>
        <translation>pose: not a number</translation>
    </message>
    <message>
        <source>tool: the robot has no tool point “%1”</source>
        <translation>tool: the robot has no tool point “%1”</translation>
    </message>
</context>
<context>
    <name>rrr::ShortcutsWindow</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Keyboard shortcuts</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Keys</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Action</translation>
    </message>
</context>
<context>
    <name>rrr::VideoExport</name>
    <message>
        <source>The video size %1×%2 must be even numbers of pixels from %3 to %4.</source>
        <translation>The video size %1×%2 must be even numbers of pixels from %3 to %4.</translation>
    </message>
    <message>
        <source>The frame rate %1 is outside 1…%2 frames per second.</source>
        <translation>The frame rate %1 is outside 1…%2 frames per second.</translation>
    </message>
    <message>
        <source>There is no path to export.</source>
        <translation>There is no path to export.</translation>
    </message>
    <message>
        <source>The path fails its check, so it is not exported. %1</source>
        <translation>The path fails its check, so it is not exported. %1</translation>
    </message>
    <message>
        <source>There is no trajectory to export.</source>
        <translation>There is no trajectory to export.</translation>
    </message>
    <message>
        <source>%1 · t = %2 s of %3 s · P = (%4, %5) %6 · θ_pot = %7 · %8</source>
        <translation>%1 · t = %2 s of %3 s · P = (%4, %5) %6 · θ_pot = %7 · %8</translation>
    </message>
    <message>
        <source>The video is already open.</source>
        <translation>The video is already open.</translation>
    </message>
    <message>
        <source>The video would have %1 frames, more than %2: lower the frame rate.</source>
        <translation>The video would have %1 frames, more than %2: lower the frame rate.</translation>
    </message>
    <message>
        <source>“%1” is neither an .mp4 nor an .avi file.</source>
        <translation>“%1” is neither an .mp4 nor an .avi file.</translation>
    </message>
    <message>
        <source>The folder of “%1” does not exist.</source>
        <translation>The folder of “%1” does not exist.</translation>
    </message>
    <message>
        <source>Cannot write the video “%1”: no video writer opens it.</source>
        <translation>Cannot write the video “%1”: no video writer opens it.</translation>
    </message>
    <message>
        <source>The video is not open.</source>
        <translation>The video is not open.</translation>
    </message>
    <message>
        <source>Cannot encode frame %1 of “%2”: %3</source>
        <translation>Cannot encode frame %1 of “%2”: %3</translation>
    </message>
    <message>
        <source>Only %1 of %2 frames were written.</source>
        <translation>Only %1 of %2 frames were written.</translation>
    </message>
    <message>
        <source>The video “%1” did not read back: %2</source>
        <translation>The video “%1” did not read back: %2</translation>
    </message>
    <message>
        <source>it does not open.</source>
        <translation>it does not open.</translation>
    </message>
    <message>
        <source>%1 frames instead of %2.</source>
        <translation>%1 frames instead of %2.</translation>
    </message>
    <message>
        <source>its first frame is not a %1×%2 picture.</source>
        <translation>its first frame is not a %1×%2 picture.</translation>
    </message>
    <message>
        <source>its last frame does not decode.</source>
        <translation>its last frame does not decode.</translation>
    </message>
</context>
<context>
    <name>rrr::VideoExportDialog</name>
    <message>
        <source>Export video</source>
        <translation>Export video</translation>
    </message>
    <message>
        <source>.mp4 (MPEG-4) or .avi (Motion JPEG)</source>
        <translation>.mp4 (MPEG-4) or .avi (Motion JPEG)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Width</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Height</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>Frame rate</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Grid</translation>
    </message>
    <message>
        <source>Legend</source>
        <translation>Legend</translation>
    </message>
    <message>
        <source>Other assembly modes</source>
        <translation>Other assembly modes</translation>
    </message>
    <message>
        <source>Workspace</source>
        <translation>Workspace</translation>
    </message>
    <message>
        <source>Trace of P</source>
        <translation>Trace of P</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Path</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Layers</translation>
    </message>
    <message>
        <source>MP4 video (*.mp4);;AVI, Motion JPEG (*.avi)</source>
        <translation>MP4 video (*.mp4);;AVI, Motion JPEG (*.avi)</translation>
    </message>
    <message>
        <source>%1 frames for %2 s of path</source>
        <translation>%1 frames for %2 s of path</translation>
    </message>
    <message>
        <source>Ink (pen down)</source>
        <translation>Ink (pen down)</translation>
    </message>
    <message>
        <source>; frames of %1 × %2 px (even sides)</source>
        <translation>; frames of %1 × %2 px (even sides)</translation>
    </message>
</context>
<context>
    <name>rrr::VideoExportJob</name>
    <message>
        <source>Writing %1…</source>
        <translation>Writing %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Export video</source>
        <translation>Export video</translation>
    </message>
    <message>
        <source>The path changed during the export; the video was not written.</source>
        <translation>The path changed during the export; the video was not written.</translation>
    </message>
    <message>
        <source>The export is already running.</source>
        <translation>The export is already running.</translation>
    </message>
    <message>
        <source>Reading %1 back…</source>
        <translation>Reading %1 back…</translation>
    </message>
    <message>
        <source>Wrote %1: %2 frames, %3×%4 at %5 fps (read back).</source>
        <translation>Wrote %1: %2 frames, %3×%4 at %5 fps (read back).</translation>
    </message>
    <message>
        <source>No MP4 writer opened, so it is Motion JPEG in AVI.</source>
        <translation>No MP4 writer opened, so it is Motion JPEG in AVI.</translation>
    </message>
    <message>
        <source>The video export was cancelled; no file was left.</source>
        <translation>The video export was cancelled; no file was left.</translation>
    </message>
</context>
<context>
    <name>rrr::ViewHint</name>
    <message>
        <source>Do not show this hint again</source>
        <translation>Do not show this hint again</translation>
    </message>
    <message>
        <source>&lt;b&gt;P&lt;/b&gt;</source>
        <translation>&lt;b&gt;P&lt;/b&gt;</translation>
    </message>
    <message>
        <source>the tool point &lt;b&gt;%1&lt;/b&gt;</source>
        <translation>the tool point &lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Drag %1 to move the platform, the &lt;b&gt;round handle&lt;/b&gt; to turn it, a &lt;b&gt;crank tip&lt;/b&gt; to turn that crank. Wheel: zoom; Shift+wheel: turn.</source>
        <translation>Drag %1 to move the platform, the &lt;b&gt;round handle&lt;/b&gt; to turn it, a &lt;b&gt;crank tip&lt;/b&gt; to turn that crank. Wheel: zoom; Shift+wheel: turn.</translation>
    </message>
</context>
<context>
    <name>rrr::control::MachineController</name>
    <message>
        <source>%1 % of the way (cranks %2°, %3°, %4°)</source>
        <translation>%1 % of the way (cranks %2°, %3°, %4°)</translation>
    </message>
    <message>
        <source>the platform would lose its assembly branch at %1</source>
        <translation>the platform would lose its assembly branch at %1</translation>
    </message>
    <message>
        <source>it would come within the type II (platform) singularity threshold at %1</source>
        <translation>it would come within the type II (platform) singularity threshold at %1</translation>
    </message>
    <message>
        <source>chain %1 would pass a type I singularity (change working mode) at %2</source>
        <translation>chain %1 would pass a type I singularity (change working mode) at %2</translation>
    </message>
    <message>
        <source>crank %1 would leave its soft limits at %2</source>
        <translation>crank %1 would leave its soft limits at %2</translation>
    </message>
    <message>
        <source>the target pose is out of reach in the present working mode</source>
        <translation>the target pose is out of reach in the present working mode</translation>
    </message>
    <message>
        <source>the crank path would arrive in another assembly mode, not at the target pose</source>
        <translation>the crank path would arrive in another assembly mode, not at the target pose</translation>
    </message>
    <message>
        <source>the machine&apos;s cranks and the target do not make a valid move</source>
        <translation>the machine&apos;s cranks and the target do not make a valid move</translation>
    </message>
    <message>
        <source>the machine is not connected</source>
        <translation>the machine is not connected</translation>
    </message>
    <message>
        <source>The controller has just started (an Arduino restarts when its port opens): its position is not known. Set zero or home before absolute moves.</source>
        <translation>The controller has just started (an Arduino restarts when its port opens): its position is not known. Set zero or home before absolute moves.</translation>
    </message>
    <message>
        <source>Cannot keep the machine state: %1</source>
        <translation>Cannot keep the machine state: %1</translation>
    </message>
    <message>
        <source>Position lost: %1</source>
        <translation>Position lost: %1</translation>
    </message>
    <message>
        <source>the E-stop is latched: clear it before moving the machine</source>
        <translation>the E-stop is latched: clear it before moving the machine</translation>
    </message>
    <message>
        <source>the machine&apos;s position is not known (it restarted or was reset): set zero or home first</source>
        <translation>the machine&apos;s position is not known (it restarted or was reset): set zero or home first</translation>
    </message>
    <message>
        <source>the jog must be a finite angle</source>
        <translation>the jog must be a finite angle</translation>
    </message>
    <message>
        <source>the speed must be a positive number</source>
        <translation>the speed must be a positive number</translation>
    </message>
    <message>
        <source>no such motor: %1</source>
        <translation>no such motor: %1</translation>
    </message>
    <message>
        <source>the jog direction must be +1 or -1</source>
        <translation>the jog direction must be +1 or -1</translation>
    </message>
    <message>
        <source>the target angles must be finite</source>
        <translation>the target angles must be finite</translation>
    </message>
    <message>
        <source>the machine&apos;s cranks do not assemble the robot (set zero first)</source>
        <translation>the machine&apos;s cranks do not assemble the robot (set zero first)</translation>
    </message>
    <message>
        <source>the zero angles must be finite</source>
        <translation>the zero angles must be finite</translation>
    </message>
    <message>
        <source>the machine is still moving</source>
        <translation>the machine is still moving</translation>
    </message>
    <message>
        <source>a set zero is still waiting for the controller</source>
        <translation>a set zero is still waiting for the controller</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <source>E-stop cleared; the controller is in alarm: Unlock (or home) before moving</source>
        <translation>E-stop cleared; the controller is in alarm: Unlock (or home) before moving</translation>
    </message>
    <message>
        <source>the E-stop is latched: clear it before resuming</source>
        <translation>the E-stop is latched: clear it before resuming</translation>
    </message>
    <message>
        <source>the E-stop is latched: clear it before homing</source>
        <translation>the E-stop is latched: clear it before homing</translation>
    </message>
    <message>
        <source>the move to the path&apos;s start: %1</source>
        <translation>the move to the path&apos;s start: %1</translation>
    </message>
    <message>
        <source>run cancelled before the path started</source>
        <translation>run cancelled before the path started</translation>
    </message>
    <message>
        <source>the machine reported the run done but is not idle at its last point</source>
        <translation>the machine reported the run done but is not idle at its last point</translation>
    </message>
    <message>
        <source>the trajectory has fewer than two samples</source>
        <translation>the trajectory has fewer than two samples</translation>
    </message>
    <message>
        <source>the segment length must be above 0 and at most 10 s</source>
        <translation>the segment length must be above 0 and at most 10 s</translation>
    </message>
    <message>
        <source>the trajectory is not solved at %1 s (check the path first)</source>
        <translation>the trajectory is not solved at %1 s (check the path first)</translation>
    </message>
    <message>
        <source>the trajectory&apos;s samples are not finite or not in time order</source>
        <translation>the trajectory&apos;s samples are not finite or not in time order</translation>
    </message>
    <message>
        <source>the path moves no motor by a step</source>
        <translation>the path moves no motor by a step</translation>
    </message>
    <message>
        <source>at %1 s of the path: %2</source>
        <translation>at %1 s of the path: %2</translation>
    </message>
    <message>
        <source>a path run started</source>
        <translation>a path run started</translation>
    </message>
    <message>
        <source>the machine is at the path&apos;s first cranks but in another assembly mode</source>
        <translation>the machine is at the path&apos;s first cranks but in another assembly mode</translation>
    </message>
    <message>
        <source>the move to the path&apos;s start is refused: %1</source>
        <translation>the move to the path&apos;s start is refused: %1</translation>
    </message>
    <message>
        <source>the move to the path&apos;s start would arrive in another assembly mode, not at the path&apos;s first pose</source>
        <translation>the move to the path&apos;s start would arrive in another assembly mode, not at the path&apos;s first pose</translation>
    </message>
    <message>
        <source>path segment %1</source>
        <translation>path segment %1</translation>
    </message>
    <message>
        <source>, line %1</source>
        <translation>, line %1</translation>
    </message>
    <message>
        <source>%1 (at %2, %3 s into the run)</source>
        <translation>%1 (at %2, %3 s into the run)</translation>
    </message>
    <message>
        <source>; the pen goes up with the E-stop</source>
        <translation>; the pen goes up with the E-stop</translation>
    </message>
    <message>
        <source>; the pen is still down</source>
        <translation>; the pen is still down</translation>
    </message>
    <message>
        <source>; the pen&apos;s state is not known (the machine could not be told to lift it)</source>
        <translation>; the pen&apos;s state is not known (the machine could not be told to lift it)</translation>
    </message>
    <message>
        <source>%1: first start, at the home cranks (%2°, %3°, %4°) and zeroed; it is kept as it is left from now on, until it is started afresh</source>
        <translation>%1: first start, at the home cranks (%2°, %3°, %4°) and zeroed; it is kept as it is left from now on, until it is started afresh</translation>
    </message>
    <message>
        <source>only the simulated machine can start afresh: real motors stand where they are</source>
        <translation>only the simulated machine can start afresh: real motors stand where they are</translation>
    </message>
    <message>
        <source>cannot forget the kept state: %1</source>
        <translation>cannot forget the kept state: %1</translation>
    </message>
    <message>
        <source>%1: started afresh; it stands at the home cranks, zeroed, when it connects</source>
        <translation>%1: started afresh; it stands at the home cranks, zeroed, when it connects</translation>
    </message>
</context>
<context>
    <name>rrr::control::MachineLog</name>
    <message>
        <source>cannot write the machine log %1: %2; the machine goes on, unlogged</source>
        <translation>cannot write the machine log %1: %2; the machine goes on, unlogged</translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation>cannot create the folder %1</translation>
    </message>
    <message>
        <source>cannot rotate it to %1</source>
        <translation>cannot rotate it to %1</translation>
    </message>
</context>
<context>
    <name>rrr::control::MachineMemoryStore</name>
    <message>
        <source>ignoring %1: %2</source>
        <translation>ignoring %1: %2</translation>
    </message>
    <message>
        <source>not a regular file</source>
        <translation>not a regular file</translation>
    </message>
    <message>
        <source>larger than %1 bytes</source>
        <translation>larger than %1 bytes</translation>
    </message>
    <message>
        <source>not JSON (%1)</source>
        <translation>not JSON (%1)</translation>
    </message>
    <message>
        <source>it belongs to another machine</source>
        <translation>it belongs to another machine</translation>
    </message>
    <message>
        <source>commanded_deg must be three finite numbers</source>
        <translation>commanded_deg must be three finite numbers</translation>
    </message>
    <message>
        <source>reported_steps must be three integers</source>
        <translation>reported_steps must be three integers</translation>
    </message>
    <message>
        <source>zeroed and estop must be true or false</source>
        <translation>zeroed and estop must be true or false</translation>
    </message>
    <message>
        <source>cannot create %1</source>
        <translation>cannot create %1</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>cannot write %1: %2</translation>
    </message>
    <message>
        <source>%1 did not read back as written%2</source>
        <translation>%1 did not read back as written%2</translation>
    </message>
    <message>
        <source>cannot remove %1: %2</source>
        <translation>cannot remove %1: %2</translation>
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
        <translation>no parallel port device given</translation>
    </message>
</context>
<context>
    <name>rrr::drive</name>
    <message>
        <source>M%1: %2° is below the soft limit %3°</source>
        <translation>M%1: %2° is below the soft limit %3°</translation>
    </message>
    <message>
        <source>M%1: %2° is above the soft limit %3°</source>
        <translation>M%1: %2° is above the soft limit %3°</translation>
    </message>
</context>
<context>
    <name>rrr::drive::GrblLink</name>
    <message>
        <source>no serial port given</source>
        <translation>no serial port given</translation>
    </message>
    <message>
        <source> (add the user to the &apos;dialout&apos; group)</source>
        <translation> (add the user to the &apos;dialout&apos; group)</translation>
    </message>
    <message>
        <source>no such device</source>
        <translation>no such device</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>cannot open %1: %2</translation>
    </message>
    <message>
        <source>cannot set up %1 at %2 baud: %3</source>
        <translation>cannot set up %1 at %2 baud: %3</translation>
    </message>
    <message>
        <source>cannot read the line settings of %1 to keep DTR</source>
        <translation>cannot read the line settings of %1 to keep DTR</translation>
    </message>
    <message>
        <source>cannot clear HUPCL on %1 to keep DTR</source>
        <translation>cannot clear HUPCL on %1 to keep DTR</translation>
    </message>
    <message>
        <source>the serial port is not open</source>
        <translation>the serial port is not open</translation>
    </message>
    <message>
        <source>not a single command line</source>
        <translation>not a single command line</translation>
    </message>
    <message>
        <source>command too long for GRBL (%1 characters, at most %2): %3</source>
        <translation>command too long for GRBL (%1 characters, at most %2): %3</translation>
    </message>
    <message>
        <source>write failed: %1</source>
        <translation>write failed: %1</translation>
    </message>
    <message>
        <source>unexpected data without line ends</source>
        <translation>unexpected data without line ends</translation>
    </message>
    <message>
        <source>serial port error</source>
        <translation>serial port error</translation>
    </message>
    <message>
        <source>no answer for %1 ms</source>
        <translation>no answer for %1 ms</translation>
    </message>
    <message>
        <source>no valid answer for %1 ms (last line: &quot;%2&quot;)</source>
        <translation>no valid answer for %1 ms (last line: &quot;%2&quot;)</translation>
    </message>
    <message>
        <source>writes to %1 are not going out</source>
        <translation>writes to %1 are not going out</translation>
    </message>
    <message>
        <source>the serial port %1 failed (cable pulled or device gone)</source>
        <translation>the serial port %1 failed (cable pulled or device gone)</translation>
    </message>
    <message>
        <source>no valid answer for %1 ms (%2 bytes that are not GRBL lines)</source>
        <translation>no valid answer for %1 ms (%2 bytes that are not GRBL lines)</translation>
    </message>
</context>
<context>
    <name>rrr::drive::GrblMachine</name>
    <message>
        <source>the settings are being read already</source>
        <translation>the settings are being read already</translation>
    </message>
    <message>
        <source>GRBL reports its settings only when idle</source>
        <translation>GRBL reports its settings only when idle</translation>
    </message>
    <message>
        <source>GRBL on %1</source>
        <translation>GRBL on %1</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>disconnected</translation>
    </message>
    <message>
        <source>Machine lost: %1</source>
        <translation>Machine lost: %1</translation>
    </message>
    <message>
        <source>Unreadable status report: %1</source>
        <translation>Unreadable status report: %1</translation>
    </message>
    <message>
        <source>Alarm %1: %2</source>
        <translation>Alarm %1: %2</translation>
    </message>
    <message>
        <source>controller reset</source>
        <translation>controller reset</translation>
    </message>
    <message>
        <source>no GRBL banner from %1 (wrong port or baud rate?)</source>
        <translation>no GRBL banner from %1 (wrong port or baud rate?)</translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation>Cannot connect: %1</translation>
    </message>
    <message>
        <source>GRBL error %1: %2</source>
        <translation>GRBL error %1: %2</translation>
    </message>
    <message>
        <source>GRBL error %1: %2 (in &quot;%3&quot;)</source>
        <translation>GRBL error %1: %2 (in &quot;%3&quot;)</translation>
    </message>
    <message>
        <source>jog cancelled</source>
        <translation>jog cancelled</translation>
    </message>
    <message>
        <source>the machine is not connected</source>
        <translation>the machine is not connected</translation>
    </message>
    <message>
        <source>GRBL takes settings only when idle</source>
        <translation>GRBL takes settings only when idle</translation>
    </message>
    <message>
        <source>jog cancel, feed hold and soft reset sent, but GRBL did not restart</source>
        <translation>jog cancel, feed hold and soft reset sent, but GRBL did not restart</translation>
    </message>
    <message>
        <source>the controller was reset or lost</source>
        <translation>the controller was reset or lost</translation>
    </message>
    <message>
        <source>Not sent: %1</source>
        <translation>Not sent: %1</translation>
    </message>
    <message>
        <source>unreadable status reports (%1 in a row; last: &quot;%2&quot;)</source>
        <translation>unreadable status reports (%1 in a row; last: &quot;%2&quot;)</translation>
    </message>
    <message>
        <source>the controller sends lines that are not GRBL (last: &quot;%1&quot;)</source>
        <translation>the controller sends lines that are not GRBL (last: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>the controller restarted (reset banner): the position is lost; set zero or home</source>
        <translation>the controller restarted (reset banner): the position is lost; set zero or home</translation>
    </message>
    <message>
        <source>jog cancel, feed hold and soft reset done: nothing queued can resume</source>
        <translation>jog cancel, feed hold and soft reset done: nothing queued can resume</translation>
    </message>
    <message>
        <source>the controller acknowledges lines it was never sent (%1 unexpected &quot;ok&quot;)</source>
        <translation>the controller acknowledges lines it was never sent (%1 unexpected &quot;ok&quot;)</translation>
    </message>
    <message>
        <source>Homing done</source>
        <translation>Homing done</translation>
    </message>
    <message>
        <source>Unlocked</source>
        <translation>Unlocked</translation>
    </message>
    <message>
        <source>Not in alarm: nothing to unlock</source>
        <translation>Not in alarm: nothing to unlock</translation>
    </message>
    <message>
        <source>after set zero the controller reports %1 steps, not %2</source>
        <translation>after set zero the controller reports %1 steps, not %2</translation>
    </message>
    <message>
        <source>the move ended in state %1 at %2 steps</source>
        <translation>the move ended in state %1 at %2 steps</translation>
    </message>
    <message>
        <source>the controller is idle at %1 steps, not at the target %2: it took the command but did not move there</source>
        <translation>the controller is idle at %1 steps, not at the target %2: it took the command but did not move there</translation>
    </message>
    <message>
        <source>the controller reports %1 at the target but never finishes</source>
        <translation>the controller reports %1 at the target but never finishes</translation>
    </message>
    <message>
        <source> (jog cancel and feed hold sent)</source>
        <translation> (jog cancel and feed hold sent)</translation>
    </message>
    <message>
        <source>the controller is not ready</source>
        <translation>the controller is not ready</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <source>Emergency stop: jog cancel and feed hold sent; soft reset follows</source>
        <translation>Emergency stop: jog cancel and feed hold sent; soft reset follows</translation>
    </message>
    <message>
        <source>Soft reset sent</source>
        <translation>Soft reset sent</translation>
    </message>
    <message>
        <source>Cannot home: %1</source>
        <translation>Cannot home: %1</translation>
    </message>
    <message>
        <source>Cannot unlock: %1</source>
        <translation>Cannot unlock: %1</translation>
    </message>
    <message>
        <source>a set zero is already waiting for the controller</source>
        <translation>a set zero is already waiting for the controller</translation>
    </message>
    <message>
        <source> (feed hold and soft reset sent, but GRBL did not restart)</source>
        <translation> (feed hold and soft reset sent, but GRBL did not restart)</translation>
    </message>
    <message>
        <source>GRBL refused run segment %1 of %2 (&quot;%3&quot;): %4</source>
        <translation>GRBL refused run segment %1 of %2 (&quot;%3&quot;): %4</translation>
    </message>
    <message>
        <source>run segment %1 does not fit a GRBL line: %2</source>
        <translation>run segment %1 does not fit a GRBL line: %2</translation>
    </message>
    <message>
        <source>run cancelled</source>
        <translation>run cancelled</translation>
    </message>
    <message>
        <source>GRBL refused the pen command %1 at run segment %2: %3</source>
        <translation>GRBL refused the pen command %1 at run segment %2: %3</translation>
    </message>
    <message>
        <source>GRBL refused the pen&apos;s settle dwell at run segment %1: %2</source>
        <translation>GRBL refused the pen&apos;s settle dwell at run segment %1: %2</translation>
    </message>
    <message>
        <source>GRBL refused to lift the pen before the move, so nothing moved: %1</source>
        <translation>GRBL refused to lift the pen before the move, so nothing moved: %1</translation>
    </message>
    <message>
        <source>%1 (after the drive&apos;s own soft reset)</source>
        <translation>%1 (after the drive&apos;s own soft reset)</translation>
    </message>
    <message>
        <source>; stopped with feed hold and soft reset, which left GRBL in alarm 3 (unlock before moving)</source>
        <translation>; stopped with feed hold and soft reset, which left GRBL in alarm 3 (unlock before moving)</translation>
    </message>
    <message>
        <source>; stopped with feed hold and soft reset</source>
        <translation>; stopped with feed hold and soft reset</translation>
    </message>
    <message>
        <source>no progress for %1 s in %2 at %3 steps (target %4)</source>
        <translation>no progress for %1 s in %2 at %3 steps (target %4)</translation>
    </message>
</context>
<context>
    <name>rrr::drive::GrblSettings</name>
    <message>
        <source>the pen&apos;s settle time must be 0 to %1 s</source>
        <translation>the pen&apos;s settle time must be 0 to %1 s</translation>
    </message>
</context>
<context>
    <name>rrr::drive::Machine</name>
    <message>
        <source>the machine is not connected</source>
        <translation>the machine is not connected</translation>
    </message>
    <message>
        <source>the machine is in alarm: unlock or home it first</source>
        <translation>the machine is in alarm: unlock or home it first</translation>
    </message>
    <message>
        <source>the machine is in feed hold: resume or reset it first</source>
        <translation>the machine is in feed hold: resume or reset it first</translation>
    </message>
    <message>
        <source>the safety door is open</source>
        <translation>the safety door is open</translation>
    </message>
    <message>
        <source>the machine is still moving</source>
        <translation>the machine is still moving</translation>
    </message>
    <message>
        <source>the machine is busy (%1)</source>
        <translation>the machine is busy (%1)</translation>
    </message>
    <message>
        <source>the speed must be a positive number</source>
        <translation>the speed must be a positive number</translation>
    </message>
    <message>
        <source>no such motor: %1</source>
        <translation>no such motor: %1</translation>
    </message>
    <message>
        <source>the jog direction must be +1 or -1</source>
        <translation>the jog direction must be +1 or -1</translation>
    </message>
    <message>
        <source>M%1 is at its soft limit</source>
        <translation>M%1 is at its soft limit</translation>
    </message>
    <message>
        <source>the machine did not finish the move within %1 s</source>
        <translation>the machine did not finish the move within %1 s</translation>
    </message>
    <message>
        <source>this machine cannot run a trajectory</source>
        <translation>this machine cannot run a trajectory</translation>
    </message>
    <message>
        <source>the trajectory has no segment to run</source>
        <translation>the trajectory has no segment to run</translation>
    </message>
    <message>
        <source>the machine is not at the trajectory&apos;s first point</source>
        <translation>the machine is not at the trajectory&apos;s first point</translation>
    </message>
    <message>
        <source>the trajectory&apos;s times must increase (knot %1)</source>
        <translation>the trajectory&apos;s times must increase (knot %1)</translation>
    </message>
    <message>
        <source>at %1 s of the trajectory: %2</source>
        <translation>at %1 s of the trajectory: %2</translation>
    </message>
</context>
<context>
    <name>rrr::drive::MotorSettings</name>
    <message>
        <source>steps/rev must be between 1 and 100000</source>
        <translation>steps/rev must be between 1 and 100000</translation>
    </message>
    <message>
        <source>microsteps must be between 1 and 256</source>
        <translation>microsteps must be between 1 and 256</translation>
    </message>
    <message>
        <source>gear ratio must be a positive number</source>
        <translation>gear ratio must be a positive number</translation>
    </message>
    <message>
        <source>soft limits must be finite with min &lt; max</source>
        <translation>soft limits must be finite with min &lt; max</translation>
    </message>
    <message>
        <source>max speed must be positive</source>
        <translation>max speed must be positive</translation>
    </message>
    <message>
        <source>acceleration must be positive</source>
        <translation>acceleration must be positive</translation>
    </message>
</context>
<context>
    <name>rrr::drive::ParportConfig</name>
    <message>
        <source>step timings must not be negative</source>
        <translation>step timings must not be negative</translation>
    </message>
    <message>
        <source>step timings must be at most 10 ms</source>
        <translation>step timings must be at most 10 ms</translation>
    </message>
    <message>
        <source>the pen&apos;s settle time must be 0 to 5 s</source>
        <translation>the pen&apos;s settle time must be 0 to 5 s</translation>
    </message>
    <message>
        <source>M%1 step</source>
        <translation>M%1 step</translation>
    </message>
    <message>
        <source>M%1 direction</source>
        <translation>M%1 direction</translation>
    </message>
    <message>
        <source>M%1 phase %2</source>
        <translation>M%1 phase %2</translation>
    </message>
    <message>
        <source>pen</source>
        <translation>pen</translation>
    </message>
    <message>
        <source>%1: no such pin</source>
        <translation>%1: no such pin</translation>
    </message>
    <message>
        <source>%1: pin %2 is used twice</source>
        <translation>%1: pin %2 is used twice</translation>
    </message>
</context>
<context>
    <name>rrr::drive::ParportMachine</name>
    <message>
        <source>Parallel port %1</source>
        <translation>Parallel port %1</translation>
    </message>
    <message>
        <source>Cannot open the parallel port: %1</source>
        <translation>Cannot open the parallel port: %1</translation>
    </message>
    <message>
        <source>Step generator: %1</source>
        <translation>Step generator: %1</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>disconnected</translation>
    </message>
    <message>
        <source>the step generator is busy</source>
        <translation>the step generator is busy</translation>
    </message>
    <message>
        <source>Step timing: %1 edges, lateness median %2 µs, p99 %3 µs</source>
        <translation>Step timing: %1 edges, lateness median %2 µs, p99 %3 µs</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <source>reset</source>
        <translation>reset</translation>
    </message>
    <message>
        <source>The parallel port drive has no homing switches: use Set zero at a known pose</source>
        <translation>The parallel port drive has no homing switches: use Set zero at a known pose</translation>
    </message>
    <message>
        <source>jog cancelled</source>
        <translation>jog cancelled</translation>
    </message>
    <message>
        <source>the step generator stopped short of the target</source>
        <translation>the step generator stopped short of the target</translation>
    </message>
    <message>
        <source>step outputs idle</source>
        <translation>step outputs idle</translation>
    </message>
    <message>
        <source>Reset: pulses stopped, nothing queued</source>
        <translation>Reset: pulses stopped, nothing queued</translation>
    </message>
    <message>
        <source>The parallel port drive has no alarm lock: nothing to unlock</source>
        <translation>The parallel port drive has no alarm lock: nothing to unlock</translation>
    </message>
    <message>
        <source>cannot set zero while the motors move</source>
        <translation>cannot set zero while the motors move</translation>
    </message>
    <message>
        <source>run cancelled</source>
        <translation>run cancelled</translation>
    </message>
    <message>
        <source>the step generator stopped short of the run&apos;s end</source>
        <translation>the step generator stopped short of the run&apos;s end</translation>
    </message>
    <message>
        <source>the parallel port failed: %1</source>
        <translation>the parallel port failed: %1</translation>
    </message>
    <message>
        <source>the parallel port failed (%1): the motors&apos; position and the pen are not known; check the port, reconnect and set zero</source>
        <translation>the parallel port failed (%1): the motors&apos; position and the pen are not known; check the port, reconnect and set zero</translation>
    </message>
</context>
<context>
    <name>rrr::drive::SimulatedMachine</name>
    <message>
        <source>Simulated machine</source>
        <translation>Simulated machine</translation>
    </message>
    <message>
        <source>Simulated machine ready</source>
        <translation>Simulated machine ready</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>disconnected</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <source>reset</source>
        <translation>reset</translation>
    </message>
    <message>
        <source>Cannot home: %1</source>
        <translation>Cannot home: %1</translation>
    </message>
    <message>
        <source>jog cancelled</source>
        <translation>jog cancelled</translation>
    </message>
    <message>
        <source>simulated motors stopped</source>
        <translation>simulated motors stopped</translation>
    </message>
    <message>
        <source>Reset: the motion was dropped</source>
        <translation>Reset: the motion was dropped</translation>
    </message>
    <message>
        <source>Reset: nothing was queued</source>
        <translation>Reset: nothing was queued</translation>
    </message>
    <message>
        <source>Unlocked</source>
        <translation>Unlocked</translation>
    </message>
    <message>
        <source>Not in alarm: nothing to unlock</source>
        <translation>Not in alarm: nothing to unlock</translation>
    </message>
    <message>
        <source>cannot set zero while moving</source>
        <translation>cannot set zero while moving</translation>
    </message>
    <message>
        <source>run cancelled</source>
        <translation>run cancelled</translation>
    </message>
    <message>
        <source>Homing cycle done: the simulated motors are at the home cranks (%1°, %2°, %3°)</source>
        <translation>Homing cycle done: the simulated motors are at the home cranks (%1°, %2°, %3°)</translation>
    </message>
    <message>
        <source>the homing cycle was interrupted by %1: the position is not known</source>
        <translation>the homing cycle was interrupted by %1: the position is not known</translation>
    </message>
    <message>
        <source>Alarm: %1; home again, or unlock and set zero</source>
        <translation>Alarm: %1; home again, or unlock and set zero</translation>
    </message>
    <message>
        <source>the E-stop</source>
        <translation>the E-stop</translation>
    </message>
    <message>
        <source>a reset</source>
        <translation>a reset</translation>
    </message>
    <message>
        <source>Homing cycle: the simulated motors run to the home switches</source>
        <translation>Homing cycle: the simulated motors run to the home switches</translation>
    </message>
</context>
<context>
    <name>rrr::drive::grbl</name>
    <message>
        <source>hard limit triggered; position lost, re-home</source>
        <translation>hard limit triggered; position lost, re-home</translation>
    </message>
    <message>
        <source>soft limit: the target exceeds the machine travel; position kept</source>
        <translation>soft limit: the target exceeds the machine travel; position kept</translation>
    </message>
    <message>
        <source>reset while in motion; position may be lost, re-home</source>
        <translation>reset while in motion; position may be lost, re-home</translation>
    </message>
    <message>
        <source>probe fail: probe not in the expected initial state</source>
        <translation>probe fail: probe not in the expected initial state</translation>
    </message>
    <message>
        <source>probe fail: probe did not contact the workpiece</source>
        <translation>probe fail: probe did not contact the workpiece</translation>
    </message>
    <message>
        <source>homing fail: reset during the homing cycle</source>
        <translation>homing fail: reset during the homing cycle</translation>
    </message>
    <message>
        <source>homing fail: safety door opened during homing</source>
        <translation>homing fail: safety door opened during homing</translation>
    </message>
    <message>
        <source>homing fail: pull-off did not clear the limit switch</source>
        <translation>homing fail: pull-off did not clear the limit switch</translation>
    </message>
    <message>
        <source>homing fail: limit switch not found within the search distance</source>
        <translation>homing fail: limit switch not found within the search distance</translation>
    </message>
    <message>
        <source>homing fail: second dual-axis limit switch not found</source>
        <translation>homing fail: second dual-axis limit switch not found</translation>
    </message>
    <message>
        <source>unknown alarm</source>
        <translation>unknown alarm</translation>
    </message>
    <message>
        <source>G-code words consist of a letter and a value; letter not found</source>
        <translation>G-code words consist of a letter and a value; letter not found</translation>
    </message>
    <message>
        <source>numeric value format is not valid or missing an expected value</source>
        <translation>numeric value format is not valid or missing an expected value</translation>
    </message>
    <message>
        <source>&apos;$&apos; system command was not recognized or supported</source>
        <translation>&apos;$&apos; system command was not recognized or supported</translation>
    </message>
    <message>
        <source>negative value received for an expected positive value</source>
        <translation>negative value received for an expected positive value</translation>
    </message>
    <message>
        <source>homing cycle is not enabled via settings</source>
        <translation>homing cycle is not enabled via settings</translation>
    </message>
    <message>
        <source>minimum step pulse time must be greater than 3 µs</source>
        <translation>minimum step pulse time must be greater than 3 µs</translation>
    </message>
    <message>
        <source>EEPROM read failed; settings restored to defaults</source>
        <translation>EEPROM read failed; settings restored to defaults</translation>
    </message>
    <message>
        <source>&apos;$&apos; command cannot be used unless GRBL is idle</source>
        <translation>&apos;$&apos; command cannot be used unless GRBL is idle</translation>
    </message>
    <message>
        <source>G-code locked out during alarm or jog state</source>
        <translation>G-code locked out during alarm or jog state</translation>
    </message>
    <message>
        <source>soft limits cannot be enabled without homing also enabled</source>
        <translation>soft limits cannot be enabled without homing also enabled</translation>
    </message>
    <message>
        <source>maximum line length exceeded</source>
        <translation>maximum line length exceeded</translation>
    </message>
    <message>
        <source>&apos;$&apos; setting value exceeds the maximum step rate supported</source>
        <translation>&apos;$&apos; setting value exceeds the maximum step rate supported</translation>
    </message>
    <message>
        <source>safety door detected as opened and door state initiated</source>
        <translation>safety door detected as opened and door state initiated</translation>
    </message>
    <message>
        <source>build info or startup line exceeded the EEPROM line length limit</source>
        <translation>build info or startup line exceeded the EEPROM line length limit</translation>
    </message>
    <message>
        <source>jog target exceeds machine travel; command ignored</source>
        <translation>jog target exceeds machine travel; command ignored</translation>
    </message>
    <message>
        <source>jog command with no &apos;=&apos; or containing prohibited G-code</source>
        <translation>jog command with no &apos;=&apos; or containing prohibited G-code</translation>
    </message>
    <message>
        <source>laser mode requires PWM output</source>
        <translation>laser mode requires PWM output</translation>
    </message>
    <message>
        <source>unsupported or invalid G-code command</source>
        <translation>unsupported or invalid G-code command</translation>
    </message>
    <message>
        <source>more than one G-code command from the same modal group</source>
        <translation>more than one G-code command from the same modal group</translation>
    </message>
    <message>
        <source>feed rate has not yet been set or is undefined</source>
        <translation>feed rate has not yet been set or is undefined</translation>
    </message>
    <message>
        <source>G-code command requires an integer value</source>
        <translation>G-code command requires an integer value</translation>
    </message>
    <message>
        <source>more than one G-code command that requires axis words</source>
        <translation>more than one G-code command that requires axis words</translation>
    </message>
    <message>
        <source>repeated G-code word</source>
        <translation>repeated G-code word</translation>
    </message>
    <message>
        <source>no axis words found in a command that requires them</source>
        <translation>no axis words found in a command that requires them</translation>
    </message>
    <message>
        <source>line number value is invalid</source>
        <translation>line number value is invalid</translation>
    </message>
    <message>
        <source>G-code command is missing a required value word</source>
        <translation>G-code command is missing a required value word</translation>
    </message>
    <message>
        <source>G59.x work coordinate systems are not supported</source>
        <translation>G59.x work coordinate systems are not supported</translation>
    </message>
    <message>
        <source>G53 only allowed with G0 and G1 motion modes</source>
        <translation>G53 only allowed with G0 and G1 motion modes</translation>
    </message>
    <message>
        <source>axis words found in a command that does not use them</source>
        <translation>axis words found in a command that does not use them</translation>
    </message>
    <message>
        <source>G2/G3 arcs need at least one in-plane axis word</source>
        <translation>G2/G3 arcs need at least one in-plane axis word</translation>
    </message>
    <message>
        <source>motion command target is invalid</source>
        <translation>motion command target is invalid</translation>
    </message>
    <message>
        <source>arc radius value is invalid</source>
        <translation>arc radius value is invalid</translation>
    </message>
    <message>
        <source>G2/G3 arcs need at least one in-plane offset word</source>
        <translation>G2/G3 arcs need at least one in-plane offset word</translation>
    </message>
    <message>
        <source>unused value words found in block</source>
        <translation>unused value words found in block</translation>
    </message>
    <message>
        <source>G43.1 tool length offset is not assigned to the configured axis</source>
        <translation>G43.1 tool length offset is not assigned to the configured axis</translation>
    </message>
    <message>
        <source>tool number greater than the maximum supported value</source>
        <translation>tool number greater than the maximum supported value</translation>
    </message>
    <message>
        <source>unknown error</source>
        <translation>unknown error</translation>
    </message>
</context>
<context>
    <name>rrr::panel</name>
    <message>
        <source>program units</source>
        <translation>program units</translation>
    </message>
    <message>
        <source>%1 to %2%3</source>
        <translation>%1 to %2%3</translation>
    </message>
    <message>
        <source>Range: %1</source>
        <translation>Range: %1</translation>
    </message>
    <message>
        <source>%1 (range %2)</source>
        <translation>%1 (range %2)</translation>
    </message>
</context>
<context>
    <name>rrr::studio::MainWindow</name>
    <message>
        <source>E-stop latched</source>
        <translation>E-stop latched</translation>
    </message>
    <message>
        <source>Every motion is refused until Clear E-stop in the Machine panel.</source>
        <translation>Every motion is refused until Clear E-stop in the Machine panel.</translation>
    </message>
    <message>
        <source>RRR Studio</source>
        <translation>RRR Studio</translation>
    </message>
    <message>
        <source>Inverse</source>
        <translation>Inverse</translation>
    </message>
    <message>
        <source>Direct</source>
        <translation>Direct</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Machine</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;Open robot…</source>
        <translation>&amp;Open robot…</translation>
    </message>
    <message>
        <source>Robot &amp;preset</source>
        <translation>Robot &amp;preset</translation>
    </message>
    <message>
        <source>&amp;Export image…</source>
        <translation>&amp;Export image…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Edit</translation>
    </message>
    <message>
        <source>&amp;Copy image</source>
        <translation>&amp;Copy image</translation>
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
        <translation>&amp;Home pose</translation>
    </message>
    <message>
        <source>Ctrl+H</source>
        <translation>Ctrl+H</translation>
    </message>
    <message>
        <source>Home &amp;cranks</source>
        <translation>Home &amp;cranks</translation>
    </message>
    <message>
        <source>Ctrl+Shift+H</source>
        <translation>Ctrl+Shift+H</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>&amp;Fit to robot</source>
        <translation>&amp;Fit to robot</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>Zoom &amp;in</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>Zoom &amp;out</translation>
    </message>
    <message>
        <source>&amp;Other assembly modes</source>
        <translation>&amp;Other assembly modes</translation>
    </message>
    <message>
        <source>Ctrl+G</source>
        <translation>Ctrl+G</translation>
    </message>
    <message>
        <source>&amp;Trace of P</source>
        <translation>&amp;Trace of P</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>&amp;Workspace at this φ</source>
        <translation>&amp;Workspace at this φ</translation>
    </message>
    <message>
        <source>Ctrl+W</source>
        <translation>Ctrl+W</translation>
    </message>
    <message>
        <source>&amp;Grid</source>
        <translation>&amp;Grid</translation>
    </message>
    <message>
        <source>&amp;Legend</source>
        <translation>&amp;Legend</translation>
    </message>
    <message>
        <source>&amp;Clear trace</source>
        <translation>&amp;Clear trace</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>&amp;About RRR Studio</source>
        <translation>&amp;About RRR Studio</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Main</translation>
    </message>
    <message>
        <source> Robot: </source>
        <translation> Robot: </translation>
    </message>
    <message>
        <source>Open robot</source>
        <translation>Open robot</translation>
    </message>
    <message>
        <source>Cannot open the robot “%1”:
%2</source>
        <translation>Cannot open the robot “%1”:
%2</translation>
    </message>
    <message>
        <source>Robot files (*.json);;All files (*)</source>
        <translation>Robot files (*.json);;All files (*)</translation>
    </message>
    <message>
        <source>Export image</source>
        <translation>Export image</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG image (*.png);;SVG drawing (*.svg)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exported %1</translation>
    </message>
    <message>
        <source>Image copied to the clipboard</source>
        <translation>Image copied to the clipboard</translation>
    </message>
    <message>
        <source>About RRR Studio</source>
        <translation>About RRR Studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;RRR Studio&lt;/h3&gt;&lt;p&gt;Kinematics of the planar 3-RRR parallel robot: inverse and direct position problems, working and assembly modes, singularities and workspace.&lt;/p&gt;&lt;p&gt;After the 2004 UNAM thesis “Análisis cinemático de un robot paralelo planar de tres grados de libertad tipo RRR”.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;RRR Studio&lt;/h3&gt;&lt;p&gt;Kinematics of the planar 3-RRR parallel robot: inverse and direct position problems, working and assembly modes, singularities and workspace.&lt;/p&gt;&lt;p&gt;After the 2004 UNAM thesis “Análisis cinemático de un robot paralelo planar de tres grados de libertad tipo RRR”.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Working mode %1   Assembly %2/%3</source>
        <translation>Working mode %1   Assembly %2/%3</translation>
    </message>
    <message>
        <source>Singularity closeness: type I %1, type II %2</source>
        <translation>Singularity closeness: type I %1, type II %2</translation>
    </message>
    <message>
        <source> — near a type-I singularity (chain %1)</source>
        <translation> — near a type-I singularity (chain %1)</translation>
    </message>
    <message>
        <source> — near a type-II singularity</source>
        <translation> — near a type-II singularity</translation>
    </message>
    <message>
        <source>%1

The robot “%2” is shown instead.</source>
        <translation>%1

The robot “%2” is shown instead.</translation>
    </message>
    <message>
        <source>The robot asked for could not be opened; see the message.</source>
        <translation>The robot asked for could not be opened; see the message.</translation>
    </message>
    <message>
        <source>P = (%1, %2) %3 &amp;nbsp; θ&lt;sub&gt;pot&lt;/sub&gt; = %4°</source>
        <translation>P = (%1, %2) %3 &amp;nbsp; θ&lt;sub&gt;pot&lt;/sub&gt; = %4°</translation>
    </message>
    <message>
        <source>The command line asked for something the robot cannot do:
%1

The robot is shown as it was instead.</source>
        <translation>The command line asked for something the robot cannot do:
%1

The robot is shown as it was instead.</translation>
    </message>
    <message>
        <source>Start-up</source>
        <translation>Start-up</translation>
    </message>
    <message>
        <source>A start-up request was refused; see the message.</source>
        <translation>A start-up request was refused; see the message.</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Path</translation>
    </message>
    <message>
        <source>Saved %1 samples to %2 (read back)</source>
        <translation>Saved %1 samples to %2 (read back)</translation>
    </message>
    <message>
        <source>Timeline and plots</source>
        <translation>Timeline and plots</translation>
    </message>
    <message>
        <source>&amp;Path</source>
        <translation>&amp;Path</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Maps</source>
        <translation>Maps</translation>
    </message>
    <message>
        <source>Saved a video of %1 frames to %2 (read back)</source>
        <translation>Saved a video of %1 frames to %2 (read back)</translation>
    </message>
    <message>
        <source>Geometry</source>
        <translation>Geometry</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Poses</translation>
    </message>
    <message>
        <source>History</source>
        <translation>History</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;opened&gt;</translation>
    </message>
    <message>
        <source>User &amp;manual</source>
        <translation>User &amp;manual</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Keyboard shortcuts</translation>
    </message>
    <message>
        <source>Robot preset or file</source>
        <translation>Robot preset or file</translation>
    </message>
    <message>
        <source>&lt;p&gt;Version %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;Version %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Open &amp;recent</translation>
    </message>
    <message>
        <source>Save robot &amp;as…</source>
        <translation>Save robot &amp;as…</translation>
    </message>
    <message>
        <source>Open &amp;session…</source>
        <translation>Open &amp;session…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>&amp;Save session</translation>
    </message>
    <message>
        <source>Save session as…</source>
        <translation>Save session as…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation>Ctrl+Shift+S</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Undo</translation>
    </message>
    <message>
        <source>Ctrl+Z</source>
        <translation>Ctrl+Z</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Redo</translation>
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
        <translation>&amp;History</translation>
    </message>
    <message>
        <source>Cannot open the session “%1”:
%2</source>
        <translation>Cannot open the session “%1”:
%2</translation>
    </message>
    <message>
        <source>Opened the session %1</source>
        <translation>Opened the session %1</translation>
    </message>
    <message>
        <source>Cannot save the session:
%1</source>
        <translation>Cannot save the session:
%1</translation>
    </message>
    <message>
        <source>Saved the session to %1 (read back)</source>
        <translation>Saved the session to %1 (read back)</translation>
    </message>
    <message>
        <source>Cannot save the robot:
%1</source>
        <translation>Cannot save the robot:
%1</translation>
    </message>
    <message>
        <source>The robot was saved, but the model refused it.</source>
        <translation>The robot was saved, but the model refused it.</translation>
    </message>
    <message>
        <source>Saved the robot to %1 (read back)</source>
        <translation>Saved the robot to %1 (read back)</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Open session</translation>
    </message>
    <message>
        <source>RRR Studio sessions (*.rrr);;All files (*)</source>
        <translation>RRR Studio sessions (*.rrr);;All files (*)</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Save session</translation>
    </message>
    <message>
        <source>RRR Studio sessions (*.rrr)</source>
        <translation>RRR Studio sessions (*.rrr)</translation>
    </message>
    <message>
        <source>Save robot as</source>
        <translation>Save robot as</translation>
    </message>
    <message>
        <source>Robot files (*.json)</source>
        <translation>Robot files (*.json)</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>E-stop, from any window, dialog or menu (while the machine moves, before anything else)</source>
        <translation>E-stop, from any window, dialog or menu (while the machine moves, before anything else)</translation>
    </message>
    <message>
        <source>Q / A, W / S, E / D</source>
        <translation>Q / A, W / S, E / D</translation>
    </message>
    <message>
        <source>Jog motor M1, M2, M3 while held (Machine panel)</source>
        <translation>Jog motor M1, M2, M3 while held (Machine panel)</translation>
    </message>
    <message>
        <source>Shift+wheel</source>
        <translation>Shift+wheel</translation>
    </message>
    <message>
        <source>Turn the platform (robot view)</source>
        <translation>Turn the platform (robot view)</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Wheel</translation>
    </message>
    <message>
        <source>Zoom (robot view)</source>
        <translation>Zoom (robot view)</translation>
    </message>
    <message>
        <source>This robot has no tool point “%1”: the pose, the path and the ink are P&apos;s again.</source>
        <translation>This robot has no tool point “%1”: the pose, the path and the ink are P&apos;s again.</translation>
    </message>
    <message>
        <source>Export &amp;drawing…</source>
        <translation>Export &amp;drawing…</translation>
    </message>
    <message>
        <source>&amp;Ink (pen down)</source>
        <translation>&amp;Ink (pen down)</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>Export drawing</source>
        <translation>Export drawing</translation>
    </message>
    <message>
        <source>There is no ink yet: play or run a path with the pen down first.</source>
        <translation>There is no ink yet: play or run a path with the pen down first.</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg);;PNG image (*.png)</source>
        <translation>SVG drawing (*.svg);;PNG image (*.png)</translation>
    </message>
    <message>
        <source>Resolution (dots per inch):</source>
        <translation>Resolution (dots per inch):</translation>
    </message>
    <message>
        <source>Exported the drawing to %1</source>
        <translation>Exported the drawing to %1</translation>
    </message>
    <message>
        <source> &amp;nbsp; %1 = (%2, %3) %4</source>
        <translation> &amp;nbsp; %1 = (%2, %3) %4</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Camera</translation>
    </message>
    <message>
        <source>&amp;Camera: measured platform</source>
        <translation>&amp;Camera: measured platform</translation>
    </message>
    <message>
        <source>Machine − camera: Δx %1, Δy %2 %3, Δφ %4°</source>
        <translation>Machine − camera: Δx %1, Δy %2 %3, Δφ %4°</translation>
    </message>
    <message>
        <source>Model − camera: Δx %1, Δy %2 %3, Δφ %4°</source>
        <translation>Model − camera: Δx %1, Δy %2 %3, Δφ %4°</translation>
    </message>
    <message>
        <source>The measurement is not recent</source>
        <translation>The measurement is not recent</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Tools</translation>
    </message>
    <message>
        <source>&amp;Calibrate camera…</source>
        <translation>&amp;Calibrate camera…</translation>
    </message>
    <message>
        <source>&amp;Print marker sheets…</source>
        <translation>&amp;Print marker sheets…</translation>
    </message>
    <message>
        <source>Calibrate &amp;robot…</source>
        <translation>Calibrate &amp;robot…</translation>
    </message>
    <message>
        <source>Path: %1</source>
        <translation>Path: %1</translation>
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
        <translation>%1 (edited)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Unsaved changes</translation>
    </message>
    <message>
        <source>The session has changes that are not saved.</source>
        <translation>The session has changes that are not saved.</translation>
    </message>
    <message>
        <source>Save them before closing?</source>
        <translation>Save them before closing?</translation>
    </message>
</context>
<context>
    <name>rrr::studio::StudioArgs</name>
    <message>
        <source>%1 needs a value.</source>
        <translation>%1 needs a value.</translation>
    </message>
    <message>
        <source>Unknown argument “%1”.</source>
        <translation>Unknown argument “%1”.</translation>
    </message>
    <message>
        <source>--robot needs a preset name or a file.</source>
        <translation>--robot needs a preset name or a file.</translation>
    </message>
    <message>
        <source>--pose “%1”: expected three numbers X,Y,PHI (PHI in degrees).</source>
        <translation>--pose “%1”: expected three numbers X,Y,PHI (PHI in degrees).</translation>
    </message>
    <message>
        <source>--cranks “%1”: expected three angles T1,T3,T5 in degrees.</source>
        <translation>--cranks “%1”: expected three angles T1,T3,T5 in degrees.</translation>
    </message>
    <message>
        <source>--mode “%1”: expected three signs such as +-+.</source>
        <translation>--mode “%1”: expected three signs such as +-+.</translation>
    </message>
    <message>
        <source>--screenshot “%1”: the file must end in .png or .svg.</source>
        <translation>--screenshot “%1”: the file must end in .png or .svg.</translation>
    </message>
    <message>
        <source>--size “%1”: expected WIDTHxHEIGHT in pixels, each 16…16384.</source>
        <translation>--size “%1”: expected WIDTHxHEIGHT in pixels, each 16…16384.</translation>
    </message>
    <message>
        <source>--lang “%1”: expected en or es.</source>
        <translation>--lang “%1”: expected en or es.</translation>
    </message>
    <message>
        <source>Give either --pose or --cranks, not both.</source>
        <translation>Give either --pose or --cranks, not both.</translation>
    </message>
    <message>
        <source>--mode applies to --pose; the cranks fix the working mode themselves.</source>
        <translation>--mode applies to --pose; the cranks fix the working mode themselves.</translation>
    </message>
    <message>
        <source>--layers: unknown layer “%1” (known: %2).</source>
        <translation>--layers: unknown layer “%1” (known: %2).</translation>
    </message>
    <message>
        <source>  FILE.rrr        a saved session to open: its robot, pose, path, layers and view
</source>
        <translation>  FILE.rrr        a saved session to open: its robot, pose, path, layers and view
</translation>
    </message>
    <message>
        <source>Give one session file, not “%1” and “%2”.</source>
        <translation>Give one session file, not “%1” and “%2”.</translation>
    </message>
    <message>
        <source>--path needs a path file.</source>
        <translation>--path needs a path file.</translation>
    </message>
    <message>
        <source>--video “%1”: the file must end in .mp4 or .avi.</source>
        <translation>--video “%1”: the file must end in .mp4 or .avi.</translation>
    </message>
    <message>
        <source>--fps “%1”: expected a whole number of frames per second, 1…%2.</source>
        <translation>--fps “%1”: expected a whole number of frames per second, 1…%2.</translation>
    </message>
    <message>
        <source>A session holds its robot: give either a session file or --robot, not both.</source>
        <translation>A session holds its robot: give either a session file or --robot, not both.</translation>
    </message>
    <message>
        <source>Give either --screenshot or --video, not both.</source>
        <translation>Give either --screenshot or --video, not both.</translation>
    </message>
    <message>
        <source>--video needs --path FILE, the path to animate.</source>
        <translation>--video needs --path FILE, the path to animate.</translation>
    </message>
    <message>
        <source>--fps applies to --video.</source>
        <translation>--fps applies to --video.</translation>
    </message>
    <message>
        <source>--size %1x%2: a video needs an even width and height.</source>
        <translation>--size %1x%2: a video needs an even width and height.</translation>
    </message>
    <message>
        <source>--size %1x%2: a video is at most %3 pixels on each side.</source>
        <translation>--size %1x%2: a video is at most %3 pixels on each side.</translation>
    </message>
    <message>
        <source>--path goes with --video or --screenshot (in the window, import a path in the Path dock).</source>
        <translation>--path goes with --video or --screenshot (in the window, import a path in the Path dock).</translation>
    </message>
    <message>
        <source>--path with --screenshot poses the robot at the path&apos;s end: leave out --pose, --cranks and the session.</source>
        <translation>--path with --screenshot poses the robot at the path&apos;s end: leave out --pose, --cranks and the session.</translation>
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
        <translation>Usage: rrr-studio [--robot NAME|FILE] [--tool NAME] [--pose X,Y,PHI | --cranks T1,T3,T5] [--mode +++]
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
</translation>
    </message>
    <message>
        <source>  --tool NAME     tool point of the robot file (default P): --pose and --path are the tool&apos;s
</source>
        <translation>  --tool NAME     tool point of the robot file (default P): --pose and --path are the tool&apos;s
</translation>
    </message>
    <message>
        <source>--tool needs a tool point&apos;s name (P, or one the robot file names).</source>
        <translation>--tool needs a tool point&apos;s name (P, or one the robot file names).</translation>
    </message>
    <message>
        <source>  --camera-image F --camera-setup S.json
                  with --screenshot: measure the platform in the picture F (markers of the
                  setup S.json) and draw it as the camera layer over the robot
</source>
        <translation>  --camera-image F --camera-setup S.json
                  with --screenshot: measure the platform in the picture F (markers of the
                  setup S.json) and draw it as the camera layer over the robot
</translation>
    </message>
    <message>
        <source>  --version       print the program&apos;s version and exit
</source>
        <translation>  --version       print the program&apos;s version and exit
</translation>
    </message>
    <message>
        <source>--camera-image needs a picture file.</source>
        <translation>--camera-image needs a picture file.</translation>
    </message>
    <message>
        <source>--camera-setup needs a camera setup file (.json).</source>
        <translation>--camera-setup needs a camera setup file (.json).</translation>
    </message>
    <message>
        <source>--camera-image needs --camera-setup S.json: it says where the markers are.</source>
        <translation>--camera-image needs --camera-setup S.json: it says where the markers are.</translation>
    </message>
    <message>
        <source>--camera-setup goes with --camera-image FILE, the picture to measure.</source>
        <translation>--camera-setup goes with --camera-image FILE, the picture to measure.</translation>
    </message>
    <message>
        <source>--camera-image goes with --screenshot (in the window, use the Camera dock).</source>
        <translation>--camera-image goes with --screenshot (in the window, use the Camera dock).</translation>
    </message>
    <message>
        <source>--camera-image draws the camera layer: add camera to --layers.</source>
        <translation>--camera-image draws the camera layer: add camera to --layers.</translation>
    </message>
    <message>
        <source>--layers camera needs --camera-image FILE and --camera-setup S.json: without a picture nothing is measured.</source>
        <translation>--layers camera needs --camera-image FILE and --camera-setup S.json: without a picture nothing is measured.</translation>
    </message>
</context>
</TS>
