// The cloud, with the spheres' hydrodynamic force and torque, at write times

if (particles.valid())
{
    particles->write();
    if (immersed)
    {
        ibm.write(particles());
    }
}
