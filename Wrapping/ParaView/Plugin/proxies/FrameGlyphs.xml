<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FrameGlyphs" class="vtkMFFrameGlyphs" label="Frame Glyphs"
                 base_proxygroup="internal_filters" base_proxyname="FrameFieldInput">
      <Documentation
        long_help="Small boxes showing the frames F of a frame field on a subsampled voxel grid."
        short_help="Boxes showing the frames.">
        Draws one parallelepiped per sampled voxel with edges along the frame vectors (the
        columns of F), scaled so that the longest frame vector of the field spans Scale Factor
        of the sample distance; relative sizes (the metric's hex sizes) stay visible. Voxels
        with Mask == 0 get no glyph. The cell array FrameAxis (0, 1, 2) names the frame vector
        normal to each face, for colouring.
      </Documentation>
      <IntVectorProperty name="Stride"
                         command="SetStride"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="1" max="16" />
        <Documentation>Glyph every Stride-th voxel along each axis (1 to 1024).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScaleFactor"
                            command="SetScaleFactor"
                            number_of_elements="1"
                            default_values="0.6">
        <DoubleRangeDomain name="range" min="0.01" max="2" />
        <Documentation>
          Size of the largest glyph relative to the sample distance (Stride times the smallest
          voxel spacing); 1e-6 to 100.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Glyphs">
        <Property name="Stride" />
        <Property name="ScaleFactor" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
