<scene version="3.0.0">
    <include filename="self_include.xml"/>
</scene>
