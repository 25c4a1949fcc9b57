<?xml version="1.0" encoding="utf-8"?>
<!-- One sphere of each material with a Dirac lobe (smooth dielectric, smooth conductor, smooth
     plastic) and a rough conductor, on a diffuse floor in front of a wall, lit by a rectangular
     area light and a point light: paths through glass and mirrors, where only BSDF sampling
     can continue and MIS must give it the whole weight. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="resx" value="96"/>
    <default name="resy" value="64"/>
    <default name="max_depth" value="6"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 2, 7" target="0, 0.7, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$resx"/>
            <integer name="height" value="$resy"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="wall">
        <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="6" y="6" z="1"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <ref id="wall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="6" y="4" z="1"/>
            <translate x="0" y="4" z="-2"/>
        </transform>
        <ref id="wall"/>
    </shape>

    <shape type="sphere">
        <point name="center" x="-2.1" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="conductor">
            <string name="material" value="Au"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="0.1, 0.4, 0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="twosided">
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.6" z="1"/>
            <rotate x="1" angle="90"/>
            <translate x="0" y="3.5" z="1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="12, 11, 10"/>
        </emitter>
    </shape>
    <emitter type="point">
        <point name="position" x="2.5" y="2.5" z="2.5"/>
        <rgb name="intensity" value="6, 6, 8"/>
    </emitter>
</scene>
