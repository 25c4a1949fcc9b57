<?xml version="1.0" encoding="utf-8"?>
<!-- One of each input format the runtime reads: binary and ASCII PLY, .serialized (format
     versions 4 and 3), a bitmap texture and an environment map. make_test_data.py writes them. -->
<scene version="3.0.0">
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0.5, 0.5, 6" target="0.5, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="32"/>
            <integer name="height" value="32"/>
        </film>
    </sensor>

    <texture type="bitmap" id="checks">
        <string name="filename" value="checks.png"/>
        <string name="filter_type" value="nearest"/>
    </texture>

    <shape type="ply">
        <string name="filename" value="tetra_binary.ply"/>
        <bsdf type="diffuse">
            <ref name="reflectance" id="checks"/>
        </bsdf>
    </shape>

    <shape type="ply">
        <string name="filename" value="tetra_ascii.ply"/>
        <transform name="to_world">
            <translate x="-3"/>
        </transform>
    </shape>

    <shape type="serialized">
        <string name="filename" value="meshes.serialized"/>
        <integer name="shape_index" value="1"/>
        <transform name="to_world">
            <translate x="2"/>
        </transform>
    </shape>

    <shape type="serialized">
        <string name="filename" value="meshes_v3.serialized"/>
        <transform name="to_world">
            <translate y="-3"/>
        </transform>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="90"/>
            <translate y="4"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="5"/>
        </emitter>
    </shape>

    <emitter type="envmap">
        <string name="filename" value="sky.exr"/>
        <float name="scale" value="0.5"/>
    </emitter>
</scene>
