<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ClothSimulation" class="vtkClothSimulation" label="Cloth Simulation">
      <Documentation
        short_help="Particle cloth simulation (Breen/Kawabata particle model)."
        long_help="Simulates a cloth with the particle model of 'Practical clothes modeling and simulation': particles at yarn crossings, stretch and compression wells (eq. 6, 7, 18) with stretch damping (section 4.1), bending (eq. 11-14, 19) and shearing (eq. 15, 17, 20) with their KES hysteresis loops (sections 3.3, 4.2), gravity, air resistance (eq. 21), explicit Euler with an adaptive (CFL) time step.">
        A time-aware source: it advertises time steps 0, OutputInterval, ..., Duration.
        Playing forward advances the cached simulation incrementally; stepping back in
        time or changing any property restarts it from t = 0. SI units throughout
        (m, kg, s, N, J). Output: a quad mesh with point arrays Velocity (m/s), Force (N),
        Strain, Curvature (weft, warp; 1/m), ShearAngle and Pinned, and field data SimulationTime, StepCount, TimeStep,
        KineticEnergy, PotentialEnergy, StretchEnergy, BendingEnergy, ShearEnergy, GravityEnergy
        and MaxStrain.
      </Documentation>

      <IntVectorProperty name="Scene" command="SetScene"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Hanging Cloth" />
          <Entry value="1" text="Cantilever Strip" />
          <Entry value="2" text="Wave To Plane" />
        </EnumerationDomain>
        <Documentation>
          Hanging Cloth: the cloth hangs in the x-z plane (z up) from its top row, pinned as
          Pinning says. Cantilever Strip: the virtual cantilever bending test (ASTM D1388,
          Peirce): a horizontal strip along x clamped by its first two columns, overhang
          (Resolution[0] - 2) x Spacing; the output adds TipAngle (degrees), BendingLength
          (Peirce's c, m) and ExpectedBendingLength ((B/W)^(1/3), m), which agree once the
          strip is at rest (set ViscousDamping to settle it). Wave To Plane (Figures 11 and
          14): a free sheet in the x-y plane released from two periods of a sine along x
          (amplitude a tenth of the wavelength); the output adds FlatnessDeviation (m, rms
          distance from the best-fit plane): it goes to 0 without Bending Hysteresis and
          stays, growing with the loop width, with it. Set Gravity to 0 0 0 to watch it
          in place.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Resolution" command="SetResolution"
        number_of_elements="2" default_values="65 65">
        <IntRangeDomain name="range" min="2 2" max="2049 2049" />
        <Documentation>
          Number of particles (yarn crossings) along the weft (x) and the warp (z). At
          least 2 in each direction.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Spacing" command="SetSpacing"
        number_of_elements="1" default_values="0.015625">
        <DoubleRangeDomain name="range" min="0.0001" max="1" />
        <Documentation>
          Rest distance sigma between neighbouring particles, in m (greater than 0). The
          default 1/64 m makes the default 65 x 65 cloth 1 m x 1 m.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Material" command="SetMaterial"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Custom" />
          <Entry value="1" text="Cotton" />
          <Entry value="2" text="Wool" />
          <Entry value="3" text="Wool/Polyester" />
        </EnumerationDomain>
        <Documentation>
          A shipped KES material (Data/materials/cotton.kes, wool.kes, wool-polyester.kes,
          compiled into the plugin): its areal weight W, bending rigidities B and
          hysteresis 2HB (warp, weft), shear rigidity G (mean of warp and weft), shear
          hysteresis 2HG and C0 (if given) are used instead of Areal Density, Bending
          Rigidity, Bending Hysteresis, Shear Rigidity, Shear Hysteresis and C0 below.
          Custom uses those properties. A Material File, when set, takes precedence. The
          fields below keep showing their own values: the preset's numbers are in its
          .kes file.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="MaterialFile" label="Material File" command="SetMaterialFile"
        number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Hints>
          <FileChooser extensions="kes" file_description="KES material files" />
        </Hints>
        <Documentation>
          Optional KES material file (the project ships Data/materials/cotton.kes, wool.kes
          and wool-polyester.kes). When set, the file's areal weight W, bending rigidities
          B (warp, weft), shear rigidity G (mean of warp and weft) bending hysteresis 2HB, shear
          hysteresis 2HG and C0 (if given) are used instead of Areal Density, Bending
          Rigidity, Bending Hysteresis, Shear Rigidity, Shear Hysteresis and C0 below. A
          malformed file is reported with its name and line.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="ArealDensity" label="Areal Density" command="SetArealDensity"
        number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0.01" max="2" />
        <Documentation>
          Fabric weight in kg/m^2 (greater than 0; 0.2 is a 200 g/m^2 cotton). Particle
          masses follow section 3.4: full area inside, half on edges, a quarter at corners.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="C0" command="SetC0"
        number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="1" max="100000" />
        <Documentation>
          C0: energy scale of one yarn segment in the stretch and compression wells
          (paper eq. 6, 7, 10), in J (greater than 0). A segment at strain e carries the
          tension 5 C0 e^4 / sigma (N).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="StretchDamping" label="Stretch Damping" command="SetStretchDamping"
        number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Decay rate c of the stretch and compression oscillations, f(t) = exp(-c t) of
          section 4.1, in 1/s (0 or more). Acts on the relative velocity along each
          segment, so a falling or swinging cloth is not slowed down by it.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BendingRigidity" label="Bending Rigidity" command="SetBendingRigidity"
        number_of_elements="2" default_values="0 0">
        <DoubleRangeDomain name="range" min="0 0" max="0.01 0.01" />
        <Documentation>
          Bending rigidity B per unit width of the weft and the warp yarns (the KES B), in
          N m (0 or more; 1 gf cm^2/cm = 9.80665e-5 N m). Each hinge of three particles
          along a yarn stores the energy sigma^2 B K^2 / 2 with the curvature
          K = 2 cos(theta/2) / sigma of the paper's Figure 3: the elastic part B K of the
          moment (Bending Hysteresis adds the loop).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BendingHysteresis" label="Bending Hysteresis" command="SetBendingHysteresis"
        number_of_elements="2" default_values="0 0">
        <DoubleRangeDomain name="range" min="0 0" max="1 1" />
        <Documentation>
          Width 2HB of the KES bending hysteresis loop of the weft and the warp yarns, in
          N m per m of width, i.e. N (0 or more; 1 gf cm/cm = 9.80665e-3 N). The moment is
          B K + (2HB/2) s, s moving to +1 while a hinge bends further and to -1 while it
          unbends (the two lines f(x) = kx -/+ d of the paper's section 4.2, k = B,
          d = 2HB/2): the loop dissipates energy and a released bend rests off flat.
          Acts on bending out of the cloth's plane.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ShearRigidity" label="Shear Rigidity" command="SetShearRigidity"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Shear rigidity G of the weave (the KES G), in N/m per radian of shear angle (0
          or more; 1 gf/cm/degree = 56.19 N/m per radian). Each of the four quadrant
          angles around a particle stores G sigma^2 phi^2 / 8, phi its departure from
          90 degrees: the elastic part G phi of the shear force (Shear Hysteresis adds the
          loop).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ShearHysteresis" label="Shear Hysteresis" command="SetShearHysteresis"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Width 2HG of the KES shear hysteresis loop (at 0.5 degrees), in N/m (0 or more;
          1 gf/cm = 0.980665 N/m). Each quadrant's shear force per length is
          G phi + (2HG/2) s, its branch s moving to +1 while the angle grows and to -1
          while it shrinks; opening and closing quadrants load separately.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ViscousDamping" label="Viscous Damping" command="SetViscousDamping"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Mass-proportional viscous damping: every particle feels -alpha m v, alpha in 1/s
          (0 or more). Not part of the paper's model; it settles a strip or a drape to its
          static shape (about twice the lowest vibration frequency damps it critically).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Gravity" command="SetGravity"
        number_of_elements="3" default_values="0 0 -9.81">
        <DoubleRangeDomain name="range" />
        <Documentation>
          Gravitational acceleration in m/s^2. z is up.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="C3" command="SetC3"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>
          C3, air resistance coefficient of eq. 21, in kg/m^3 (0 or more). Each particle
          feels C3 a |n.U| U, with a its area, n the surface normal and U the wind
          relative to the particle. 0 is vacuum; about 0.6 is air (half the density of
          air times the drag coefficient of a flat plate).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Wind" command="SetWind"
        number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" />
        <Documentation>
          Velocity of the air in m/s (acts only when C3 is above 0).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Pinning" command="SetPinning"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="Two Top Corners" />
          <Entry value="2" text="Top Edge" />
        </EnumerationDomain>
        <Documentation>
          Which particles of the hanging cloth are held in place.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Integrator" command="SetIntegrator"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Explicit Euler" />
        </EnumerationDomain>
        <Documentation>
          Time integrator. Explicit Euler is the paper's eq. 25: velocities from the
          current forces, then positions from the new velocities (symplectic Euler).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Duration" command="SetDuration"
        number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.001" max="1000" />
        <Documentation>
          Simulated time span offered to the animation, in s (greater than 0).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="OutputInterval" label="Output Interval" command="SetOutputInterval"
        number_of_elements="1" default_values="0.04">
        <DoubleRangeDomain name="range" min="0.0001" max="10" />
        <Documentation>
          Simulated time between two output time steps, in s (greater than 0 and at most
          Duration). The adaptive step lands exactly on each output time.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CFL" command="SetCFL"
        number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>
          Courant number of the adaptive step, in (0, 1]: no particle moves more than
          CFL x Spacing per step, and dt x omega_max stays below 2 CFL, omega_max being
          the highest vibration frequency of the current configuration.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MinTimeStep" label="Min Time Step" command="SetMinTimeStep"
        number_of_elements="1" default_values="1e-08">
        <DoubleRangeDomain name="range" min="1e-12" max="0.01" />
        <Documentation>
          Smallest allowed time step, in s (greater than 0). A configuration that needs a
          smaller step stops the run with an error instead of crawling.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxTimeStep" label="Max Time Step" command="SetMaxTimeStep"
        number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="1e-08" max="0.1" />
        <Documentation>
          Largest allowed time step, in s (at least MinTimeStep).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>Output times advertised to the animation, s.</Documentation>
      </DoubleVectorProperty>

      <IdTypeVectorProperty name="StepsComputed" command="GetStepsComputed"
        information_only="1" number_of_elements="1" default_values="0">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Time steps computed since the source was created, re-simulations included.
        </Documentation>
      </IdTypeVectorProperty>

      <Hints>
        <!-- Sources > Cloth > Cloth Simulation (and Sources > Alphabetical). -->
        <ShowInMenu category="Cloth" />
      </Hints>

      <PropertyGroup label="Cloth">
        <Property name="Scene" />
        <Property name="Resolution" />
        <Property name="Spacing" />
        <Property name="Pinning" />
      </PropertyGroup>
      <PropertyGroup label="Fabric">
        <Property name="Material" />
        <Property name="MaterialFile" />
        <Property name="ArealDensity" />
        <Property name="C0" />
        <Property name="StretchDamping" />
        <Property name="BendingRigidity" />
        <Property name="BendingHysteresis" />
        <Property name="ShearRigidity" />
        <Property name="ShearHysteresis" />
        <Property name="ViscousDamping" />
      </PropertyGroup>
      <PropertyGroup label="Environment">
        <Property name="Gravity" />
        <Property name="C3" />
        <Property name="Wind" />
      </PropertyGroup>
      <PropertyGroup label="Time">
        <Property name="Integrator" />
        <Property name="Duration" />
        <Property name="OutputInterval" />
        <Property name="CFL" />
        <Property name="MinTimeStep" />
        <Property name="MaxTimeStep" />
      </PropertyGroup>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
