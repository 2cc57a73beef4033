// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demProperties

Description
    The physics and the controls of a demCloud from
    constant/<cloudName>Properties, each keyword checked strictly (an
    unknown or missing keyword, or a value out of range, stops with a
    FatalIOError naming the dictionary, the keyword and the range):
    densities, gravity and buoyancy, the substeps per step, holding all
    particles, a prescribed motion, and the vector kernel (vectorise: the
    widest of the CPU, avx512, avx2 or none).

Usage
    \verbatim
    rhoP            2500;           // particle density [kg/m^3], (0, inf)
    rhoF            1000;           // fluid density [kg/m^3], [0, inf)
    g               (0 -9.81 0);    // gravity [m/s^2]
    buoyancy        yes;            // weight (rhoP - rhoF) V g; no: rhoP V g
    nSubSteps       auto;           // substeps per step: auto or [1, inf)
    substepsPerContact 10;          // with auto: [1, inf), default 10
    holdAll         no;             // optional: hold every particle fixed
    prescribedMotion                // optional
    {
        U       (0.1 0 0);
        omega   (0 0 0);
    }
    vectorise       yes;            // optional: yes, avx512, avx2, no
    \endverbatim
    In code:
    \verbatim
    const demProperties props(dict);
    props.netDensity();             // rhoP - rhoF with buoyancy, else rhoP
    props.lanes();                  // 8, 4 or 0
    \endverbatim

SourceFiles
    demProperties.C

\*---------------------------------------------------------------------------*/

#ifndef demProperties_H
#define demProperties_H

#include "dictionary.H"
#include "vector.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demProperties
{
    // Private data

        scalar rhoP_;
        scalar rhoF_;
        vector g_;
        bool buoyancy_;
        bool holdAll_;

        //- Given translational and angular velocity of every mobile
        //  particle (prescribedMotion), if prescribed_
        bool prescribed_;
        vector prescribedU_;
        vector prescribedOmega_;

        //- Lanes of the vector kernels (demLanes.H): 8 (AVX-512), 4
        //  (AVX2), 0 (none: the scalar loop)
        label lanes_;

        //- Substeps per step; 0: derived from the contact duration
        label nSubSteps_;
        scalar substepsPerContact_;


    // Private Member Functions

        //- The keyword vectorise: the lanes of the kernels
        void readVectorise(const dictionary& dict);

        //- The optional dictionary prescribedMotion
        void readPrescribedMotion(const dictionary& dict);

        //- The keyword nSubSteps
        void readSubSteps(const dictionary& dict);


public:

    // Constructors

        //- Construct from constant/<cloudName>Properties
        explicit demProperties(const dictionary& dict);


    // Member Functions

        scalar rhoP() const
        {
            return rhoP_;
        }

        scalar rhoF() const
        {
            return rhoF_;
        }

        const vector& g() const
        {
            return g_;
        }

        bool buoyancy() const
        {
            return buoyancy_;
        }

        //- The density of the weight: rhoP - rhoF with buoyancy, else rhoP
        scalar netDensity() const
        {
            return buoyancy_ ? rhoP_ - rhoF_ : rhoP_;
        }

        //- The weight of a sphere of diameter d [N] (net of buoyancy with
        //  buoyancy)
        vector weight(const scalar d) const
        {
            return (netDensity()*constant::mathematical::pi/6*pow3(d))*g_;
        }

        //- Are all particles held (at the start)?
        bool holdAll() const
        {
            return holdAll_;
        }

        bool prescribed() const
        {
            return prescribed_;
        }

        const vector& prescribedU() const
        {
            return prescribedU_;
        }

        const vector& prescribedOmega() const
        {
            return prescribedOmega_;
        }

        label lanes() const
        {
            return lanes_;
        }

        //- Substeps per step; 0: auto
        label nSubSteps() const
        {
            return nSubSteps_;
        }

        scalar substepsPerContact() const
        {
            return substepsPerContact_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
