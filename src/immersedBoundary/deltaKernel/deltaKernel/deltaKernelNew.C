// SPDX-License-Identifier: GPL-3.0-or-later
#include "deltaKernel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::deltaKernel> Foam::deltaKernel::New
(
    const dictionary& dict
)
{
    const word kernelType(dict.getOrDefault<word>("kernel", "roma3"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(kernelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'kernel' in dictionary " << dict.name() << " is '"
            << kernelType << "'; allowed values are "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return cstrIter()(dict);
}


// ************************************************************************* //
