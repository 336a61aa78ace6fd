<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeHexPolycubeHexMesher" class="vtkPolycubeHexMesher" label="Polycube Hex Mesher">
      <Documentation
        short_help="All-hex mesh of a shape through its valid polycube (output of gHBECVT Polycube)."
        long_help="Grids the polycube, maps the grid back to the shape, pillows and smooths it.">
        Snaps the chart planes of a valid polycube (the Labeled Surface output of gHBECVT Polycube) to an
        integer lattice of cell size h, fills the polycube with axis-aligned hexes, maps them back onto the
        shape (boundary vertices through the polycube triangle holding them, interior by a harmonic map), adds a
        pillow layer along the boundary, and smooths with a scaled-Jacobian guard and an optimization of the
        worst hexes. Output "Hex Mesh": hexahedra only, coloured by ScaledJacobian (vtkMeshQuality), with
        MinScaledJacobian, MeanScaledJacobian, NumberOfInvertedCells, the HausdorffDistance and the MeanDistance
        to the input in field data; output "Parametric Hex Mesh": the same hexes on the polycube; output "Surface
        Distance": the input surface coloured by SurfaceDistance, each point's distance to the hex mesh's
        boundary, which shows where the mesh misses the shape.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The Labeled Surface output of gHBECVT Polycube, with PolycubeValid = 1 (an invalid polycube is an
          error, not a broken mesh).
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="CellSize" command="SetCellSize" number_of_elements="1" default_values="0.03">
        <DoubleRangeDomain name="range" min="0.0001" max="1"/>
        <Documentation>
          Edge length h of the grid cells, relative to the polycube's bounding-box diagonal. Halving it gives
          about eight times as many hexes.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetNumberOfCells" command="SetTargetNumberOfCells" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          When positive, h is chosen so that the polycube holds about this many grid cells (before pillowing),
          and Cell Size is ignored.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfCells" command="SetMaximumNumberOfCells" number_of_elements="1" default_values="20000000">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          The largest grid made, in cells (before pillowing). A Cell Size or Target Number Of Cells that would
          give more is refused with an error naming the cell size that would fit, and the output is empty. A hex
          takes about 1 KiB through the meshing: the default, 20 million, stays within 24 GiB.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AcceptableScaledJacobian" command="SetAcceptableScaledJacobian" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          A grid with no inverted hex is tried again with smaller cells (0.85, 0.7, 0.6 and 0.5 times the cell
          size, the best kept) while its worst hex's scaled Jacobian is below this; 0: only inverted hexes cause
          a retry. The Cell Size in the output's field data is the one used.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Pillowing" command="SetPillowing" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add one layer of hexes along the boundary, so that no hex keeps two faces on the boundary along the
          polycube's edges (those hexes flatten where the shape is smooth).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1" default_values="30">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>
          Sweeps of Laplacian smoothing in which a vertex move is kept only if the worst scaled Jacobian around
          the vertex does not get worse.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OptimizationIterations" command="SetOptimizationIterations" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>
          Rounds of gradient ascent on the scaled Jacobian of the worst hexes; stops early when no move helps.
          Also run after each relaxation round, in which all the hexes move together, boundary vertices sliding on the input.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProjectToSurface" command="SetProjectToSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Let boundary vertices slide during smoothing, projected back onto the input surface (polycube edges on
          sharp creases stay put); off: the boundary stays where the parametric mapping put it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryFitting" command="SetBoundaryFitting" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Last step of the smoothing: where the hex mesh's boundary misses the input by more than 0.3 boundary
          edges (a tip, an ear, a crease no vertex sits on), the vertices of the nearest boundary faces slide on the
          input towards the missed part, each move kept when no hex around it falls below the smaller of its
          worst scaled Jacobian and 0.4 (never below the mesh's worst). The creases of a CAD tessellation are
          sampled along their length and pull from closer, so that boundary vertices go onto them and hex edges
          follow them. Needs ProjectToSurface.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Grid">
        <Property name="CellSize"/>
        <Property name="TargetNumberOfCells"/>
        <Property name="MaximumNumberOfCells"/>
        <Property name="AcceptableScaledJacobian"/>
        <Property name="Pillowing"/>
      </PropertyGroup>
      <PropertyGroup label="Smoothing">
        <Property name="SmoothingIterations"/>
        <Property name="OptimizationIterations"/>
        <Property name="ProjectToSurface"/>
        <Property name="BoundaryFitting"/>
      </PropertyGroup>

      <OutputPort name="Hex Mesh" index="0" id="port0"/>
      <OutputPort name="Parametric Hex Mesh" index="1" id="port1"/>
      <OutputPort name="Surface Distance" index="2" id="port2"/>
      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
