// The cloud with the spheres' hydrodynamic force and torque, at write times

if (ibm.active())
{
    particles->write();
    ibm.write(particles());
}
